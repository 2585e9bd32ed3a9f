# A maze-like workspace (§1: "maze-like environments require the previous concourse of a
# path-planner"): a cup of overlapping obstacles opens towards the start and hides the goal
# behind its back. Heading straight for the goal leads into the cup, where reflexes alone
# are trapped; the planner's subgoals lead around it.
name: maze
room: [0.0, 0.0, 10.0, 10.0]
goal: [8.8, 5.0]
obstacles:
  - {center: [7.0, 5.0], radius: 0.5}
  - {center: [6.94, 5.6], radius: 0.5}
  - {center: [6.77, 6.17], radius: 0.5}
  - {center: [6.49, 6.7], radius: 0.5}
  - {center: [6.1, 7.16], radius: 0.5}
  - {center: [5.6, 7.5], radius: 0.5}
  - {center: [5.0, 7.72], radius: 0.5}
  - {center: [6.94, 4.4], radius: 0.5}
  - {center: [6.77, 3.83], radius: 0.5}
  - {center: [6.49, 3.3], radius: 0.5}
  - {center: [6.1, 2.84], radius: 0.5}
  - {center: [5.6, 2.5], radius: 0.5}
  - {center: [5.0, 2.28], radius: 0.5}
training_starts: [[1.5, 5.0], [2.5, 4.5], [2.5, 5.5]]
