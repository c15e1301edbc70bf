# sim_kinematic: see its README section in docs/ (filled in by its issue).
