# Activation levels gamma of the thesis (§3.2.1, after De Troyer et al. [1], [54]): where each
# muscle is most active and which way its activity falls. The thesis gives the peaks and the
# directions, not the rates: linear ramps to 0 at the far extremes are Pneuma's reading.
# Format: src/anatomy/fibres/activation_rules.h. Scale the whole map with the solver's gamma
# level (0.3 in quiet breathing, §3.2.3).
pneuma_activation: 1
groups:
  # 1 near the sternum, falling to 0 at the costochondral junctions
  parasternal_intercostal:
    value: 1.0
    ramps:
      - {along: sternal, from: 0, to: 1, to_value: 0}
  # 1 dorsally in interspace 1-2, falling caudally and ventrally to the lower ribs
  external_intercostal:
    value: 1.0
    ramps:
      - {along: interspace, from: 0, to: 1, to_value: 0}
      - {along: ventral, from: 0, to: 1, to_value: 0}
  # 1 in the lowest interspace, falling cranially and ventrally to the upper ribs
  internal_intercostal:
    value: 1.0
    ramps:
      - {along: interspace, from: 1, to: 0, to_value: 0}
      - {along: ventral, from: 0, to: 1, to_value: 0}
  # uniform
  diaphragm_costal:
    value: 1.0
  diaphragm_crural:
    value: 1.0
