# expect: 4:7: error: invalid YAML: end of sequence flow not found
name: broken
states: [x, y
inputs: [u1]
