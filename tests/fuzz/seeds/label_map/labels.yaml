labels:
  1: {tissue: lung, side: left}
  2: {tissue: lung, side: right}
  3: {tissue: rib}
  4: {tissue: rib, side: right, index: 7}
  5: {tissue: vertebra, index: T8}
  6: {tissue: costal_cartilage, side: left, index: 2}
  7: {tissue: heart}
  8: ignore
  9: rib_left_7
