{scene: x, task: [{sequence: [{parallel: [{wait: 0}, {sequence: [{grip: a}]}]}]}]}
