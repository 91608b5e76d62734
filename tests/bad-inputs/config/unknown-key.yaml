display:
  fulscreen: true
