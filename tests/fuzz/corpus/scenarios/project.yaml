# Named planning problems for `fourws plan` and `fourws bench plan`: poses [x, y, yaw] in
# metres and radians (world frame). Project maps are relative to this file; "shared:" maps to
# the shared maps folder (../shared/maps beside the checkout).
maps:
  open_field: open_field.yaml
  warehouse: warehouse.yaml
  doorway: doorway.yaml
  yard: yard.yaml
  maze: maze.yaml
  depot: shared:nav2/depot.yaml
  tb3_sandbox: shared:nav2/tb3_sandbox.yaml
scenarios:
  - {name: open_diagonal, map: open_field, start: [1.5, 1.5, 0.0], goal: [18.5, 13.5, 1.5708]}
  - {name: warehouse_aisles, map: warehouse, start: [4.0, 3.35, 0.0], goal: [20.0, 10.95, 3.1416]}
  - {name: doorway_crab, map: doorway, start: [2.0, 1.5, 0.0], goal: [12.0, 8.0, 0.0]}
  - {name: yard_cross, map: yard, start: [1.5, 1.5, 0.7854], goal: [18.5, 18.5, 0.7854]}
  - {name: maze_corners, map: maze, start: [0.825, 0.825, 0.0], goal: [14.325, 14.325, 1.5708]}
  - {name: depot_across, map: depot, start: [2.0, 7.5, 0.0], goal: [27.5, 12.5, 1.5708]}
  # tb3_sandbox is drawn for a 0.2 m TurtleBot: the paper robot (0.75 x 0.80 m checked) fits
  # neither between its pillars nor round them, only in the strip above them.
  - {name: tb3_top_strip, map: tb3_sandbox, start: [-0.4, 1.85, 0.0], goal: [0.5, 1.85, 1.5708]}
