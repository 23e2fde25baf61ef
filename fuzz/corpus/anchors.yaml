frames:
  - &f {name: f1, xyz: [1, 2, 3]}
  - *f
task:
  - &s {wait: 1}
  - sequence: [*s, *s]
