# Parameters of the example talker components (bringup/*.yaml load it for each talker).
/**:
  ros__parameters:
    period_ms: 50
