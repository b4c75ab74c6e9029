# plant_sim_node params for the paper example: the plant of config/paper_example_plant.yaml
# from x(0) = (-5, -5, 10), a known sine u and an unknown sine v the observer never sees.
rate: 100.0
x0: [-5.0, -5.0, 10.0]
u: {type: sine, amplitude: 1.0, frequency: 0.2, phase: 0.0}
v: {type: sine, amplitude: 2.0, frequency: 0.5, phase: 0.0}
noise_sigma: 0.0
seed: 1
