# Human reference values that `armswing compare RUN_DIR` sets a walk beside (docs/against_people.md).
#
# The values and their sources come from the project's reference sheet, human_walking_reference.md
# in the shared data folder beside the repository (../shared/data/ from its root): published values,
# and values computed from public experimental data of the named studies, about 1.3 m/s unless a
# row says otherwise. The bands are issue 12's "Done when" bands
# where it gives one; a measure without a band is shown for reference only (not counted).
#
# Each measure:
#   id        unique name (compare.json, the figures)
#   measure   what it is, in words
#   summary   where its value is in the run's summary.json (a JSON pointer)
#   unit      the unit the value is shown in; `scale` (default 1) multiplies the summary's value into it
#   low, high the band (inclusive); either may be left out (unbounded on that side)
#   human     the human value in words
#   source    short citation of `human`
band_source: issue 12, Done when
measures:
  - id: shoulder_flex_range_left
    measure: shoulder flexion range, left
    summary: /steady_state/arms/left/shoulder_flex_deg/range
    unit: deg
    low: 8
    high: 30
    human: 12.3 ± 2.9°, 11.7°; arm arc ≈ 30°
    source: Falisse 2019, Hamner data; Perry 1992
  - id: shoulder_flex_range_right
    measure: shoulder flexion range, right
    summary: /steady_state/arms/right/shoulder_flex_deg/range
    unit: deg
    low: 8
    high: 30
    human: 12.3 ± 2.9°, 11.7°; arm arc ≈ 30°
    source: Falisse 2019, Hamner data; Perry 1992
  - id: shoulder_abd_range_left
    measure: shoulder abduction range, left
    summary: /steady_state/arms/left/shoulder_abd_deg/range
    unit: deg
    high: 10
    human: 7.5 … 9.2°
    source: Falisse 2019, Hamner data
  - id: shoulder_abd_range_right
    measure: shoulder abduction range, right
    summary: /steady_state/arms/right/shoulder_abd_deg/range
    unit: deg
    high: 10
    human: 7.5 … 9.2°
    source: Falisse 2019, Hamner data
  - id: shoulder_rot_range_left
    measure: humeral rotation range, left
    summary: /steady_state/arms/left/shoulder_rot_deg/range
    unit: deg
    high: 12
    human: 6.5 … 9.3°
    source: Falisse 2019, Hamner data
  - id: shoulder_rot_range_right
    measure: humeral rotation range, right
    summary: /steady_state/arms/right/shoulder_rot_deg/range
    unit: deg
    high: 12
    human: 6.5 … 9.3°
    source: Falisse 2019, Hamner data
  - id: elbow_flex_range_left
    measure: elbow flexion range, left
    summary: /steady_state/arms/left/elbow_flex_deg/range
    unit: deg
    high: 30
    human: 25 … 33°
    source: Falisse 2019, Hamner data
  - id: elbow_flex_range_right
    measure: elbow flexion range, right
    summary: /steady_state/arms/right/elbow_flex_deg/range
    unit: deg
    high: 30
    human: 25 … 33°
    source: Falisse 2019, Hamner data
  - id: elbow_flex_min_left
    measure: elbow flexion, smallest, left
    summary: /steady_state/arms/left/elbow_flex_deg/min
    unit: deg
    low: 5
    human: always within 10 … 38°
    source: Falisse 2019, Hamner data
  - id: elbow_flex_min_right
    measure: elbow flexion, smallest, right
    summary: /steady_state/arms/right/elbow_flex_deg/min
    unit: deg
    low: 5
    human: always within 10 … 38°
    source: Falisse 2019, Hamner data
  - id: elbow_flex_max_left
    measure: elbow flexion, largest, left
    summary: /steady_state/arms/left/elbow_flex_deg/max
    unit: deg
    high: 45
    human: always within 10 … 38°
    source: Falisse 2019, Hamner data
  - id: elbow_flex_max_right
    measure: elbow flexion, largest, right
    summary: /steady_state/arms/right/elbow_flex_deg/max
    unit: deg
    high: 45
    human: always within 10 … 38°
    source: Falisse 2019, Hamner data
  - id: shoulder_stride_to_step_left
    measure: shoulder flexion stride/step amplitude, left
    summary: /steady_state/arms/left/shoulder_flex_amplitude_deg/stride_to_step
    unit: "–"
    low: 2
    human: over 4 (one swing per stride)
    source: Falisse 2019, Hamner data
  - id: shoulder_stride_to_step_right
    measure: shoulder flexion stride/step amplitude, right
    summary: /steady_state/arms/right/shoulder_flex_amplitude_deg/stride_to_step
    unit: "–"
    low: 2
    human: over 4 (one swing per stride)
    source: Falisse 2019, Hamner data
  - id: corr_opposite_hip_left
    measure: corr. left shoulder with right hip flexion
    summary: /steady_state/arms/left/corr_opposite_hip
    unit: "–"
    low: 0.8
    human: r ≈ 0.9 (lag 1-2°)
    source: Falisse 2019, Hamner data
  - id: corr_opposite_hip_right
    measure: corr. right shoulder with left hip flexion
    summary: /steady_state/arms/right/corr_opposite_hip
    unit: "–"
    low: 0.8
    human: r ≈ 0.9 (lag 1-2°)
    source: Falisse 2019, Hamner data
  - id: free_moment_peak_left
    measure: peak free moment, left foot's stance
    summary: /steady_state/free_moment_peak_Nm/left
    unit: N·m
    low: 1.5
    high: 6
    human: 3.4 ± 1.4 N·m (≈ 1.1 m/s)
    source: Almosnino 2009
  - id: free_moment_peak_right
    measure: peak free moment, right foot's stance
    summary: /steady_state/free_moment_peak_Nm/right
    unit: N·m
    low: 1.5
    high: 6
    human: 3.4 ± 1.4 N·m (≈ 1.1 m/s)
    source: Almosnino 2009
  - id: angular_momentum_cancellation
    measure: vertical angular momentum cancelled
    summary: /steady_state/angular_momentum_z/cancellation
    unit: "%"
    scale: 100
    human: about 80 %
    source: Herr & Popovic 2008
