cycle_period_ms: 1.0
buses:
  - name: s
    interface: can3
    bitrate: 1000000
    skin: {first_cell_id: 100, cells: 40, period_ms: 5}
