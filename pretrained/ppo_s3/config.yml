n_envs: 16
n_timesteps: 1500000
policy: MlpPolicy
n_steps: 256
batch_size: 512
n_epochs: 5
gamma: 0.995
gae_lambda: 0.95
learning_rate: 0.0003
clip_range: 0.2
ent_coef: 0.0
vf_coef: 0.5
max_grad_norm: 0.5
policy_kwargs:
  net_arch:
    pi:
    - 64
    - 64
    vf:
    - 128
    - 128
  activation_fn: tanh
  log_std_init: -1.6
residual_init: zero
normalize:
  norm_obs: true
  norm_reward: true
  clip_obs: 10.0
env_kwargs: {}
eval:
  freq: 100000
  compliances:
  - 1.0
  - 25.0
  - 100.0
  - 250.0
  - 400.0
  - 630.0
  n_episodes: 8
checkpoint_freq: 100000
