cycle_period_ms: 1.0
buses:
  - {[name]: a, interface: can0}
