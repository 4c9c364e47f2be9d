# dem/: filled in by its issue.
