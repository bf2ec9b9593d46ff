# analysis: statistics and the study analysis from plain tables (issue: analysis).
# No sources yet; the target is added with the first of them.
