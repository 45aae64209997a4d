{body: {height: 1.9, mass: 90, sex: male}, gait: {type: static, steps: 200}, sim: {timestep: 1e-4}}
