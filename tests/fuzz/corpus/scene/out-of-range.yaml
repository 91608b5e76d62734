scene: {name: x, duration_s: 1e400, fps: 30}
noodles: {count: -3}
