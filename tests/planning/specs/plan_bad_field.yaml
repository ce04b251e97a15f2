# `wbp plan` on a bad spec: a misspelt field (line 7) is one error line naming file, line, field.
model: ../../../models/quadruped/quadruped.urdf
nominal: ../../../models/quadruped/nominal_state.json
knots: 6
duration: 0.2
cost:
  velocty: 0.01
