# Tests of sim_kinematic (added by its issue).
