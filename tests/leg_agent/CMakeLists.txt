# Tests of leg_agent (added by its issue).
