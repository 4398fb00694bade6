# PPO hyperparameters for BridgeWalk-v0 (rl-zoo3 style: keyed by env id; exponents as !!float).
# Keys: the stable_baselines3.PPO constructor arguments, plus the training keys documented in
# agents/factory.py (n_envs, n_timesteps, normalize, env_kwargs, residual_init, eval, checkpoint_freq).
# Override any key from the command line: python train.py --algo ppo n_steps=512 policy_kwargs.log_std_init=-2

BridgeWalk-v0:
  n_envs: 16                       # walkers stepped in one compiled call
  n_timesteps: !!float 1.5e6       # the default run: ~7 min on the 2-core development machine (pretrained/README.md);
                                   # its best model (validation, at 3e5) is pretrained/ppo_s0/
  policy: MlpPolicy
  n_steps: 256                     # 4096 transitions per update (16 x 256 = 2.6 s of walking per env)
  batch_size: 512
  n_epochs: 5
  gamma: 0.995                     # horizon ~2 s (200 control steps): a resonance builds up over seconds
  gae_lambda: 0.95
  learning_rate: !!float 3.0e-4
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  policy_kwargs:
    net_arch: {pi: [64, 64], vf: [128, 128]}
    activation_fn: tanh
    log_std_init: -1.6             # sigma 0.2 x residual limit: the baseline walks under sigma 0.1-0.3 noise
  residual_init: zero              # last policy layer zeroed: the first policy is the baseline
  normalize: {norm_obs: true, norm_reward: true, clip_obs: 10.0}
  env_kwargs: {}                   # BridgeWalk-v0 config overrides (configs/env/bridgewalk.yaml)
  eval:
    freq: 100000                   # environment steps between evaluations
    compliances: [1.0, 25.0, 100.0, 250.0, 400.0, 630.0]   # around and beyond the baseline's critical compliance (pretrained/report.json)
    n_episodes: 8                  # per compliance (validation seeds from 5000; evaluate.py tests on 10000+)
  checkpoint_freq: 100000          # environment steps between checkpoints (a SIGKILL loses at most this)
