# A 5-component pipeline (talker -> 4 listeners) under one lifecycle manager: the bring-up
# benchmark (`afford bench bringup`) measures how long it takes to reach Active.
launch:
  - container:
      name: pipeline_container
      executor: multi
      components:
        - {package: afford_composition, plugin: afford_composition::Talker, name: stage1, parameters: [config/talker.yaml]}
        - {package: afford_composition, plugin: afford_composition::Listener, name: stage2, remaps: {chatter: /stage1/chatter}}
        - {package: afford_composition, plugin: afford_composition::Listener, name: stage3, remaps: {chatter: /stage1/chatter}}
        - {package: afford_composition, plugin: afford_composition::Listener, name: stage4, remaps: {chatter: /stage1/chatter}}
        - {package: afford_composition, plugin: afford_composition::Listener, name: stage5, remaps: {chatter: /stage1/chatter}}
  - lifecycle_manager:
      name: pipeline_manager
      node_names: [stage1, stage2, stage3, stage4, stage5]
      autostart: true
