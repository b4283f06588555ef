pneuma: 1
output_root: out
cases:
  p2: {seg: a.txt}
steps:
  first:
    stage: selftest
    inputs: {source: "${case.seg}"}
    outputs: {result: first.txt}
  second:
    stage: selftest
    matrix: {mode: [x, y]}
    inputs: {source: "${first.result}"}
    outputs: {result: "second/${matrix.mode}.txt"}
    params: {message: "${ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿmatrix.mode}"}
  gather:
    stage: selftest
    cases: [p2]
    inputs: {source: "${second.result}"}
    outputs: {result: gather.txt}
targets:
  seconds: [second]
default: [seconds, gather]
