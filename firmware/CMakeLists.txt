# ramo-firmware — supervisor, cycle executor, perception hand-off (issue 9).
