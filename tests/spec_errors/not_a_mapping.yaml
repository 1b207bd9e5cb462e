# expect: 1:1: error: expected a mapping of spec keys, got a list
- name: car
- states: [x]
