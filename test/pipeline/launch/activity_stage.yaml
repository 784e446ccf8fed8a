# The activity stage alone, under a namespace, for the fault tests (test_activity_faults): the
# test publishes the labeling stage's messages itself.
launch:
  - arg: {name: model}
  - arg: {name: namespace, default: /}
  - container:
      name: stage_container
      namespace: $(var namespace)
      components:
        - {package: afford_components, plugin: afford_components::Activity, name: activity,
           parameters: [{model: "$(var model)", max_videos: 4}]}
  - lifecycle_manager:
      name: stage_manager
      namespace: $(var namespace)
      node_names: [activity]
      autostart: true
      bond_timeout: 2.0
