gait: 5
