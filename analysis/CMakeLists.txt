# analysis: see its README section in docs/ (filled in by its issue).
