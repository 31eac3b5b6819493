# Paper Table III with the residual policy on GLOSA (mdp.base_controller: glosa, chosen on the
# validation seeds by configs/sweeps/ablation.yaml), evaluated on 25 TEST seeds.
name: table3_residual
base: ../quickstart.yaml
set: {eval.episodes: 25, eval.every: 50, logging.mcap: none, mdp.base_controller: glosa, ars.step_size: 0.05}
grid:
  mdp.weights:
    - {energy: 1.0, delay: 1.0}
    - {energy: 1.0, delay: 2.0}
    - {energy: 1.0, delay: 3.0}
    - {energy: 1.0, delay: 4.0}
    - {energy: 1.0, delay: 5.0}
    - {energy: 1.0, delay: 6.0}
    - {energy: 2.0, delay: 1.0}
    - {energy: 3.0, delay: 1.0}
    - {energy: 4.0, delay: 1.0}
    - {energy: 5.0, delay: 1.0}
    - {energy: 6.0, delay: 1.0}
  seed: [0]
controllers: [ars, idm, glosa]
parallel: 2
