# Sources of wbp::core's robot-model part: the Model, URDF loading (urdfdom + tinyxml2 for the
# Drake dialect), frames YAML files and the robot-state JSON format.
target_sources(wbp_core PRIVATE
  model.cc
  rpy.cc
  inertia.cc
  package_path.cc
  urdf_xml_reader.cc
  urdf_validation.cc
  urdf_dialect.cc
  urdf_loader.cc
  urdf_visuals.cc
  frames_file.cc
  robot_state.cc)
