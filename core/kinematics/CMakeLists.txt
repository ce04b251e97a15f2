target_sources(wbp_core PRIVATE)
