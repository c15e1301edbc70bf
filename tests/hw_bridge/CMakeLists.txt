# Tests of hw_bridge (added by its issue).
