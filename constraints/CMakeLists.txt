# wbp::constraints — the constraint plugins and their registry (see README.md).
