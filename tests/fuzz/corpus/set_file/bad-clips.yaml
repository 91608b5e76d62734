set: {name: "../x"}
clips:
  - {name: a, scene: ../../etc/passwd}
  - {name: a, scene: a.yaml, render: {frames: [5, 2]}}
