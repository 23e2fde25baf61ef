scene: minimal
robots:
  - {name: r, model: ur10e}
