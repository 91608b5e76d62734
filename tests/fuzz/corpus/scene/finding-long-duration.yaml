scene: {duration_s: 1e6}
pan:
  motion: [{kind: sine, axis: x, amplitude_m: 0.01, frequency_hz: 1}]
