// Turning logits into a discrete action, as SB3's CategoricalDistribution
// does: deterministic = argmax of the probabilities, stochastic = a draw
// from softmax(logits).
#pragma once

#include <random>
#include <span>

namespace neuroaction::policy {

// Index of the largest logit; ties go to the lowest index and a NaN counts as
// the largest value, both as torch.argmax does. `logits` must not be empty.
int ArgmaxAction(std::span<const float> logits);

// torch.distributions.Categorical(logits=logits).probs in float32, computed
// the way torch (1.9 and later, CPU) computes it for one row:
//   Categorical normalises: m = max(logits),
//     lse = log(sum_i exp(logits_i - m)) + m   (m replaced by 0 in the
//     addition when it is infinite, as torch.logsumexp does),
//     z_i = logits_i - lse;
//   probs = softmax(z): e_i = exp(z_i - max(z)), p_i = e_i * (1 / sum_i e_i).
// Every operation is one float32 rounding; the sums are accumulated in
// torch's orders: logsumexp's (torch.sum's row_sum, four partial sums over
// i mod 4, tail elements onto the first, then the partial sums in order)
// and softmax's (left to right, for rows shorter than a SIMD vector, i.e.
// below 8 actions). exp and log are glibc's expf/logf; torch's vectorised
// kernels (MKL VML or Sleef, within 1 ulp) can differ from them in the last
// bit, so ties decided by that bit alone are not guaranteed to agree.
// `probabilities` must be as long as `logits`, which must not be empty.
void CategoricalProbabilities(std::span<const float> logits, std::span<float> probabilities);

// SB3's deterministic action, predict(obs, deterministic=True):
// argmax(Categorical(logits).probs), the lowest index among equal maximal
// probabilities. Logits closer than about one float32 ulp of the logsumexp
// (1.2e-7 for logsumexp near 1) give equal probabilities, so this can differ
// from ArgmaxAction: logits {0.1f, nextafter(0.1f, 1), 0, 0, 0} give 0 here
// (as in SB3) and 1 from ArgmaxAction. `logits` must not be empty.
int DeterministicAction(std::span<const float> logits);

// A draw from softmax(logits), computed in double after subtracting the
// largest logit. Consumes exactly one output of `rng`, so a seeded generator
// gives a reproducible sequence of actions. If the largest logit is not
// finite (+inf or NaN) the softmax is undefined and this falls back to
// ArgmaxAction (still consuming one output). `logits` must not be empty.
int SampleSoftmaxAction(std::span<const float> logits, std::mt19937_64& rng);

}  // namespace neuroaction::policy
