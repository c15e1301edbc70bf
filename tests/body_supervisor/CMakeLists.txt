# Tests of body_supervisor (added by its issue).
