# Two example components in one container, brought up by a lifecycle manager (talker first).
# Run: afford launch bringup/talker_listener.yaml   (Ctrl-C stops everything)
launch:
  - container:
      name: talker_listener_container
      executor: single
      components:
        - package: afford_composition
          plugin: afford_composition::Talker
          name: talker
          parameters: [config/talker.yaml]
          remaps: {chatter: words}
        - package: afford_composition
          plugin: afford_composition::Listener
          name: listener
          remaps: {chatter: words}
  - lifecycle_manager:
      name: lifecycle_manager
      node_names: [talker, listener]
      autostart: true
      bond_timeout: 4.0
