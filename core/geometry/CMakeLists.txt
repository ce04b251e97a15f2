# Sources of wbp::core's small geometry helpers.
target_sources(wbp_core PRIVATE plane_tangent_basis.cc)
