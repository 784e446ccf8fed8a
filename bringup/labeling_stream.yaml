# The real-features path: FeatureSource replays a features folder on `features`, Labeling labels
# each video online and publishes `labels` (LabelUpdate); `stream_end` says when the replay is over.
# Run: afford launch bringup/labeling_stream.yaml   (then e.g. afford topic echo /labels)
# Labeling comes up first; the source starts once `features` has a subscriber.
launch:
  - container:
      name: labeling_stream_container
      executor: multi
      components:
        - {package: afford_components, plugin: afford_components::Labeling, name: labeling, parameters: [config/labeling_stream.yaml]}
        - {package: afford_components, plugin: afford_components::FeatureSource, name: feature_source, parameters: [config/labeling_stream.yaml]}
  - lifecycle_manager:
      name: labeling_stream_manager
      node_names: [labeling, feature_source]
      autostart: true
