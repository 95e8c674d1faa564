# ramo::learn — offline PPCA fit of demonstrations (allocates; not on the real-time path).
