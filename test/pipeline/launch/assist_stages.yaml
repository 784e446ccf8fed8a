# The assistive pipeline's stages without the feature source and the summary, under a namespace,
# for the fault tests (test_assist_faults): the test publishes the features itself.
launch:
  - arg: {name: model}
  - arg: {name: namespace, default: /}
  - container:
      name: stages_container
      namespace: $(var namespace)
      components:
        - {package: afford_components, plugin: afford_components::Labeling, name: labeling,
           parameters: [{model: "$(var model)", video_timeout: 3.0}]}
        - {package: afford_components, plugin: afford_components::Activity, name: activity,
           parameters: [{model: "$(var model)"}]}
        - {package: afford_components, plugin: afford_components::Planner, name: planner}
  - lifecycle_manager:
      name: stages_manager
      namespace: $(var namespace)
      node_names: [planner, activity, labeling]
      autostart: true
