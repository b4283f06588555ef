cases:
  a: {seg: a.txt}
steps:
  one:
    stage: selftest
    inputs: {source: "${two.result}"}
    outputs: {result: one.txt}
  two:
    stage: selftest
    inputs: {source: "${one.result}"}
    outputs: {result: ../../two.txt}
