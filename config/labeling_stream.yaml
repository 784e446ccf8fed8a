# Parameters of bringup/labeling_stream.yaml: replay subject 1's 31 ground-truth videos at the
# recording's pace and label them online with the fold-1 model of `afford evaluate` (its test
# subject is subject 1). Paths are relative to the repository root, where `afford launch` runs.
feature_source:
  ros__parameters:
    features_folder: ../shared/cad120/features/groundtruth
    folds_folder: ../shared/cad120/folds
    annotations_folder: ../shared/cad120/annotations
    subject: 1
    rate: 1.0
labeling:
  ros__parameters:
    model: results/groundtruth/models/full_fold1.model
    engine: exact
    window: 0
    video_timeout: 60.0
