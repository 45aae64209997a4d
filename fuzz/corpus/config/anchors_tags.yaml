defaults: &d {steps: 4}
gait: *d
body:
  height: !!float 1.8
  <<: {mass: 70}
