# fem/: filled in by its issue.
