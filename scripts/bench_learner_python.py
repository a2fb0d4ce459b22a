#!/usr/bin/env python3
"""The same published CoDER/RAD SAC architecture and update, written plainly in
PyTorch as a researcher would: the baseline that coder_bench_learner is
compared with. Prints `sac updates/s: X` and `contrastive iterations/s: Y`.

Sizes: 2 cameras (6 channels), 100 px images randomly cropped to 84, batch 128.
"""
import math
import sys
import time

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

if sys.argv[1:2] in (["-h"], ["--help"]):
    print(__doc__.strip())
    sys.exit(0)
if sys.argv[1:]:
    print(f"bench_learner_python.py: takes no arguments, got {sys.argv[1:]}\n"
          "Usage: scripts/bench_learner_python.py", file=sys.stderr)
    sys.exit(2)
torch.set_num_threads(2)
torch.manual_seed(0)
BATCH, CHANNELS, IMAGE, CROP, FEATURE, HIDDEN, ACTIONS = 128, 6, 100, 84, 50, 1024, 4


def random_crop(images, size):
    n, _, h, w = images.shape
    top = np.random.randint(0, h - size + 1, n)
    left = np.random.randint(0, w - size + 1, n)
    return np.stack([img[:, t:t + size, l:l + size] for img, t, l in zip(images, top, left)])


def weight_init(m):
    if isinstance(m, nn.Linear):
        nn.init.orthogonal_(m.weight.data)
        m.bias.data.fill_(0.0)
    elif isinstance(m, nn.Conv2d):
        m.weight.data.fill_(0.0)
        m.bias.data.fill_(0.0)
        mid = m.weight.size(2) // 2
        nn.init.orthogonal_(m.weight.data[:, :, mid, mid], nn.init.calculate_gain("relu"))


class Encoder(nn.Module):
    def __init__(self):
        super().__init__()
        self.convs = nn.ModuleList([nn.Conv2d(CHANNELS, 32, 3, stride=2)] +
                                   [nn.Conv2d(32, 32, 3, stride=1) for _ in range(3)])
        self.fc = nn.Linear(32 * 35 * 35, FEATURE)
        self.ln = nn.LayerNorm(FEATURE)

    def forward(self, obs, detach=False):
        h = obs / 255.0
        for conv in self.convs:
            h = torch.relu(conv(h))
        h = h.flatten(1)
        if detach:
            h = h.detach()
        return self.ln(self.fc(h))


class Actor(nn.Module):
    def __init__(self):
        super().__init__()
        self.encoder = Encoder()
        self.trunk = nn.Sequential(nn.Linear(FEATURE, HIDDEN), nn.ReLU(), nn.Linear(HIDDEN, HIDDEN),
                                   nn.ReLU(), nn.Linear(HIDDEN, 2 * ACTIONS))
        self.apply(weight_init)

    def forward(self, obs, detach=False):
        mu, log_std = self.trunk(self.encoder(obs, detach)).chunk(2, dim=-1)
        log_std = -10 + 0.5 * (2 - -10) * (torch.tanh(log_std) + 1)
        noise = torch.randn_like(mu)
        pi = mu + noise * log_std.exp()
        log_pi = (-0.5 * noise.pow(2) - log_std).sum(-1, keepdim=True) - 0.5 * math.log(
            2 * math.pi) * ACTIONS
        mu, pi = torch.tanh(mu), torch.tanh(pi)
        log_pi -= torch.log(F.relu(1 - pi.pow(2)) + 1e-6).sum(-1, keepdim=True)
        return mu, pi, log_pi, log_std


class Critic(nn.Module):
    def __init__(self):
        super().__init__()
        self.encoder = Encoder()

        def head():
            return nn.Sequential(nn.Linear(FEATURE + ACTIONS, HIDDEN), nn.ReLU(),
                                 nn.Linear(HIDDEN, HIDDEN), nn.ReLU(), nn.Linear(HIDDEN, 1))

        self.q1, self.q2 = head(), head()
        self.apply(weight_init)

    def forward(self, obs, action, detach=False):
        z = torch.cat([self.encoder(obs, detach), action], dim=1)
        return self.q1(z), self.q2(z)


def soft_update(net, target, tau):
    for p, tp in zip(net.parameters(), target.parameters()):
        tp.data.copy_(tau * p.data + (1 - tau) * tp.data)


actor, critic, critic_target = Actor(), Critic(), Critic()
critic_target.load_state_dict(critic.state_dict())
for a, c in zip(actor.encoder.convs, critic.encoder.convs):  # shared conv weights
    a.weight, a.bias = c.weight, c.bias
log_alpha = torch.tensor([math.log(0.1)], requires_grad=True)
actor_opt = torch.optim.Adam(actor.parameters(), lr=1e-3, betas=(0.9, 0.999))
critic_opt = torch.optim.Adam(critic.parameters(), lr=1e-3, betas=(0.9, 0.999))
alpha_opt = torch.optim.Adam([log_alpha], lr=1e-4, betas=(0.5, 0.999))
W = torch.rand(FEATURE, FEATURE, requires_grad=True)
cpc_opt = torch.optim.Adam(list(critic.encoder.parameters()) + [W], lr=1e-3)

rng = np.random.default_rng(1)
obs_raw = rng.integers(0, 256, (BATCH, CHANNELS, IMAGE, IMAGE), dtype=np.uint8)
next_raw = rng.integers(0, 256, (BATCH, CHANNELS, IMAGE, IMAGE), dtype=np.uint8)
action = torch.rand(BATCH, ACTIONS) * 2 - 1
reward = (torch.arange(BATCH) % 7 == 0).float().unsqueeze(1)
not_done = torch.ones(BATCH, 1)


def update(step):
    obs = torch.as_tensor(random_crop(obs_raw, CROP)).float()
    next_obs = torch.as_tensor(random_crop(next_raw, CROP)).float()
    with torch.no_grad():
        _, next_pi, next_log_pi, _ = actor(next_obs)
        tq1, tq2 = critic_target(next_obs, next_pi)
        target_q = reward + not_done * 0.99 * (torch.min(tq1, tq2) - log_alpha.exp() * next_log_pi)
    q1, q2 = critic(obs, action)
    critic_loss = F.mse_loss(q1, target_q) + F.mse_loss(q2, target_q)
    critic_opt.zero_grad()
    critic_loss.backward()
    critic_opt.step()
    if step % 2 == 0:
        _, pi, log_pi, _ = actor(obs, detach=True)
        aq1, aq2 = critic(obs, pi, detach=True)
        actor_loss = (log_alpha.exp().detach() * log_pi - torch.min(aq1, aq2)).mean()
        actor_opt.zero_grad()
        actor_loss.backward()
        actor_opt.step()
        alpha_loss = (log_alpha.exp() * (-log_pi - -ACTIONS).detach()).mean()
        alpha_opt.zero_grad()
        alpha_loss.backward()
        alpha_opt.step()
        soft_update(critic.q1, critic_target.q1, 0.01)
        soft_update(critic.q2, critic_target.q2, 0.01)
        soft_update(critic.encoder, critic_target.encoder, 0.05)


def contrastive():
    anchor = torch.as_tensor(random_crop(obs_raw, CROP)).float()
    positive = torch.as_tensor(random_crop(obs_raw, CROP)).float()
    z_a = critic.encoder(anchor)
    with torch.no_grad():
        z_pos = critic_target.encoder(positive)
    logits = z_a @ W @ z_pos.T
    logits = logits - logits.max(1, keepdim=True)[0]
    loss = F.cross_entropy(logits, torch.arange(BATCH))
    cpc_opt.zero_grad()
    loss.backward()
    cpc_opt.step()
    soft_update(critic.encoder, critic_target.encoder, 0.05)


def rate(fn, warmup, count):
    for i in range(warmup):
        fn(i)
    start = time.perf_counter()
    for i in range(count):
        fn(i)
    return count / (time.perf_counter() - start)


print(f"PyTorch {torch.__version__}, {torch.get_num_threads()} threads")
print(f"contrastive iterations/s: {rate(lambda i: contrastive(), 2, 10):.2f}")
print(f"sac updates/s: {rate(update, 2, 20):.2f}")
