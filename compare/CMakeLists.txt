# compare/: filled in by its issue.
