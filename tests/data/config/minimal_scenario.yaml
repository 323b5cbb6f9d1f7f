name: steady
wind:
  tws: "20 kn"
  twa: "120 deg"
