cycle_period_ms: 1.0
buses:
  - name: a
    interface: can0
    bitrate: 1000000
    drives:
      - {joint: j1, node_id: 1, counts_per_rev: 1048576}
      - {joint: j2, node_id: 1, counts_per_rev: 1048576}
