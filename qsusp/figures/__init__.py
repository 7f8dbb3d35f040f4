"""The thesis's figures, one module per chapter: each draws its chapter's figures from result files only (the
report never recomputes). The figure rules' scripts call these functions."""
