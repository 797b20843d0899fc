# The sweep of the Slurm test (scripts/slurm_single_node.sh): the default world's sash under the
# joint law, two values of kappa_d, three perturbed seeds (6 episodes, short ones).
name: slurm
groups:
  - name: sash
    world: ../../worlds/default.yaml
    mechanisms: [sash]
    controllers: [joint]
    grid:
      joint.kappa_d_N_per_s: [200, 300]
    seeds: 3
    perturb: {mass: 0.1, friction: 0.3}
