%YAML 1.1
# A one-distribution rosdistro index (REP 153, the format of upstream's index-v4.yaml) for the
# test command's offline rosdep database: noetic, with the subset distribution file beside it.
---
distributions:
  noetic:
    distribution: [noetic/distribution.yaml]
    distribution_status: end-of-life
    distribution_type: ros1
    python_version: 3
type: index
version: 4
