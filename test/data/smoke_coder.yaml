# A small network and short schedule so that a whole coder_experiment run
# (demos, pre-training, SAC, evaluations) takes seconds in the tests.
threads: 1
encoder:
  filters: 8
  feature_dim: 16
actor:
  hidden_dim: 64
critic:
  hidden_dim: 64
sac:
  batch_size: 16
  actor_bc_weight: 0.2  # config/coder.yaml's: the term is on in CoDER runs
pretrain:
  iterations: 10
  batch_size: 16
bc:
  epochs: 5
  batch_size: 16
