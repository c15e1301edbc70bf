# Tests of integration (added by its issue).
