# hw_bridge: see its README section in docs/ (filled in by its issue).
