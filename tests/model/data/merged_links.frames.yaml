# Frames of merged_links.urdf, read automatically because of the file name.
frames:
  - name: base_front        # on a body
    parent: base
    xyz: [0.2, 0, 0]
  - name: tool_tip          # on a merged link, rotated
    parent: tool
    xyz: [0, 0, 0.05]
    rpy: [0, 1.5707963267948966, 0]
  - name: tool_tip_offset   # on another frame of this file
    parent: tool_tip
    xyz: [0.01, 0, 0]
