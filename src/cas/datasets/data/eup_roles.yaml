# Action roles for the critical-action reduction (cas.datasets.eup), for domains whose own file does not
# carry `role:` annotations. A domain file's `role:` on an action wins over this table.
# navigation: the action brings the agent to (or its attention onto) its first argument; a later action
# on that argument, or on something located there, implies it.
# Suggested for src/cas/domain/data/home.yaml (owned by the core): `role: navigation` on these actions.
home:
  move_to: navigation
  approach: navigation
  find: navigation
