/* The dead-band self-test firmware: fog_selftest.h states the procedure and the maths. */
#include "fog_selftest.h"

_Static_assert(sizeof(fst_state) == FST_STATE_SIZE, "fst_state must keep its documented size");

/* t quantiles (99.5 %) for n - 1 = 1 .. 15 degrees of freedom, times 100. */
static const uint16_t kStudent995[FST_MAX_READINGS] = {0,   6366, 992, 584, 460, 403, 371, 350,
                                                       336, 325,  317, 311, 305, 301, 298, 295};

static uint64_t magnitude(int64_t x) { return x < 0 ? (uint64_t)0 - (uint64_t)x : (uint64_t)x; }

static uint64_t isqrt64(uint64_t x) {
  uint64_t r = 0;
  uint64_t bit = (uint64_t)1 << 62;
  while (bit > x) bit >>= 2;
  while (bit != 0) {
    if (x >= r + bit) {
      x -= r + bit;
      r = (r >> 1) + bit;
    } else {
      r >>= 1;
    }
    bit >>= 2;
  }
  return r;
}

/* a b / c, truncated toward zero, through a 128-bit product made of 32-bit halves; saturates at +-(2^63 - 1). */
static int64_t muldiv(int64_t a, int64_t b, int64_t c) {
  if (c == 0) return 0;
  const int negative = (a < 0) ^ (b < 0) ^ (c < 0);
  const uint64_t ua = magnitude(a), ub = magnitude(b), uc = magnitude(c);
  const uint64_t a0 = ua & 0xffffffffu, a1 = ua >> 32, b0 = ub & 0xffffffffu, b1 = ub >> 32;
  const uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  const uint64_t mid = (p00 >> 32) + (p01 & 0xffffffffu) + (p10 & 0xffffffffu);
  uint64_t lo = (p00 & 0xffffffffu) | (mid << 32);
  uint64_t hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
  if (hi >= uc) return negative ? -INT64_MAX : INT64_MAX;
  /* Restoring division of hi:lo by uc, one quotient bit a step. */
  uint64_t q = 0;
  for (int i = 0; i < 64; ++i) {
    const uint64_t carry = hi >> 63;
    hi = (hi << 1) | (lo >> 63);
    lo <<= 1;
    q <<= 1;
    if (carry || hi >= uc) {
      hi -= uc;
      q |= 1u;
    }
  }
  if (q > (uint64_t)INT64_MAX) q = (uint64_t)INT64_MAX;
  return negative ? -(int64_t)q : (int64_t)q;
}

/* sqrt(a^2 + b^2) for a, b >= 0, scaled down first so that the squares fit. */
static int64_t hypot64(int64_t a, int64_t b) {
  int shift = 0;
  while (a > ((int64_t)1 << 30) || b > ((int64_t)1 << 30)) {
    a >>= 1;
    b >>= 1;
    ++shift;
  }
  return (int64_t)(isqrt64((uint64_t)(a * a + b * b)) << shift);
}

/* exp(-x) in Q30 for x >= 0 in Q16: x halved k times to at most 1/8, the series to the 4th power (relative error
 * below 3e-7), squared k times. */
static int64_t exp_neg_q30(int64_t x_q16) {
  if (x_q16 <= 0) return (int64_t)1 << 30;
  if (x_q16 > ((int64_t)20 << 16)) return 0;
  int64_t u = x_q16 << 14; /* Q30 */
  int k = 0;
  while (u > ((int64_t)1 << 27)) {
    u >>= 1;
    ++k;
  }
  const int64_t one = (int64_t)1 << 30;
  const int64_t u2 = (u * u) >> 30, u3 = (u2 * u) >> 30, u4 = (u3 * u) >> 30;
  int64_t e = one - u + u2 / 2 - u3 / 6 + u4 / 24;
  while (k-- > 0) e = (e * e) >> 30;
  return e;
}

/* ln(r) in Q30 for r >= 1 in Q30: the integer part of log2 by normalising, 30 fraction bits by squaring, times
 * ln 2 (744261118 = ln 2 2^30). */
static int64_t ln_q30(int64_t r_q30) {
  const uint64_t one = (uint64_t)1 << 30;
  uint64_t r = (uint64_t)r_q30;
  if (r <= one) return 0;
  int64_t log2 = 0;
  while (r >= 2 * one) {
    r >>= 1;
    log2 += (int64_t)one;
  }
  for (int bit = 29; bit >= 0; --bit) {
    r = (r * r) >> 30;
    if (r >= 2 * one) {
      r >>= 1;
      log2 += (int64_t)1 << bit;
    }
  }
  return muldiv(log2, 744261118, (int64_t)one);
}

static void put64(uint8_t* p, int64_t v) {
  const uint64_t u = (uint64_t)v;
  for (int i = 0; i < 8; ++i) p[i] = (uint8_t)(u >> (8 * i));
}
static void put32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = (uint8_t)(v >> (8 * i));
}
static int64_t get64(const uint8_t* p) {
  uint64_t u = 0;
  for (int i = 0; i < 8; ++i) u |= (uint64_t)p[i] << (8 * i);
  return (int64_t)u;
}

static void start_run(fst_state* s) {
  for (int i = 0; i < FST_BLOCKS; ++i) s->blocks[i] = 0;
  s->partial = 0;
  s->previous_y = 0;
  s->abs_diff = 0;
  s->run = 0;
  s->block_len = 1;
  s->partial_n = 0;
  s->block_count = 0;
  s->diff_n = 0;
}

void fst_init(fst_state* s, const fst_config* config) {
  uint8_t* bytes = (uint8_t*)s;
  for (size_t i = 0; i < sizeof *s; ++i) bytes[i] = 0;
  s->taus_per_output = config->taus_per_output > 0 ? config->taus_per_output : 1;
  s->sum_shift = config->sum_shift;
  s->max_periods = config->max_periods > 0 ? config->max_periods : 1;
  s->max_readings = config->max_readings < 1                  ? 1
                    : config->max_readings > FST_MAX_READINGS ? FST_MAX_READINGS
                                                              : config->max_readings;
  s->state = FST_IDLE;
}

/* y M in rate-word units: -S 2^sum_shift. */
static int64_t scaled_output(const fst_state* s, int64_t sum) {
  const int64_t y = s->sum_shift >= 0 ? sum * ((int64_t)1 << s->sum_shift) : sum / ((int64_t)1 << -s->sum_shift);
  return -y;
}

/* The raw reading of the run that a reset just ended, from two windows of W periods, the run's first and last
 * (w = k/2 of its k blocks each), Delta periods apart, with sums S1 and S2 of y: for y = A exp(-t / T)
 *     S1 / S2 = exp(Delta / T),   so   T = Delta / ln(S1 / S2)
 * Kept: S2 (rate-word units times periods), W, d = the reset's time after the last window's start (half periods:
 * the reset falls in the middle of its period on average), the run's T (periods, Q8; 0 when y does not decay) and
 * sigma_w. 0 when the run cannot give one. */
static int take_reading(fst_state* s, int side, int n) {
  const uint32_t k = s->block_count;
  if (k < 2) return 0;
  const uint32_t w = k / 2;
  const int64_t window = (int64_t)w * s->block_len;
  int64_t first = 0, last = 0;
  for (uint32_t i = 0; i < k; ++i) {
    if (i < w) first += s->blocks[i];
    if (i >= k - w) last += s->blocks[i];
  }
  const int64_t delta = (int64_t)(k - w) * s->block_len;
  int64_t period_q8 = 0;
  if (last != 0 && (first > 0) == (last > 0) && magnitude(first) > magnitude(last)) {
    const int64_t ln = ln_q30(muldiv(first, (int64_t)1 << 30, last));
    if (ln > 0) period_q8 = muldiv(delta << 8, (int64_t)1 << 30, ln);
  }
  s->window_sum[side][n] = muldiv(last, 1, s->taus_per_output);
  s->window[side][n] = window;
  s->d_half[side][n] = 2 * (window + (int64_t)s->partial_n) + 1;
  s->run_period_q8[side][n] = period_q8;
  /* sigma_w: the window mean's noise, sqrt(pi)/2 E|dy| / sqrt(W). */
  int64_t sigma_w = 0;
  if (s->diff_n > 0) {
    const int64_t sigma_y = muldiv(s->abs_diff, 227, 256 * (int64_t)s->diff_n);
    sigma_w = muldiv(sigma_y, 256, (int64_t)isqrt64((uint64_t)window << 16));
  }
  s->sigma_w[side][n] = sigma_w;
  return 1;
}

/* T pooled over every reading so far (output periods, Q8): their mean; 0 if none had one. */
static int64_t pooled_period_q8(const fst_state* s) {
  int64_t sum = 0, n = 0;
  for (int side = 0; side < 2; ++side) {
    for (int i = 0; i < s->count[side]; ++i) {
      if (s->run_period_q8[side][i] > 0) {
        sum += s->run_period_q8[side][i];
        ++n;
      }
    }
  }
  return n > 0 ? sum / n : 0;
}

/* Reading i of a side, with T pooled: x = W_level - y(t_reset),
 *     y(t_reset) = S2 exp(-d / T) / (T (1 - exp(-W / T)))   = (S2 / W) g exp(-d / T),  g = (W/T) / (1 - exp(-W/T))
 * and its sigma: sigma_w with the reset's timing within its period (the ramp's move over half a period, y / 2T per
 * period, uniform: / sqrt(3)). Without a T, the window's mean. */
static int64_t edge(const fst_state* s, int side, int i, int64_t period_q8, int64_t* sigma) {
  const int64_t level = side == 0 ? s->hi : s->lo;
  const int64_t window = s->window[side][i];
  const int64_t mean = s->window_sum[side][i] / window;
  int64_t y_reset = mean;
  int64_t timing = 0;
  if (period_q8 > 0) {
    const int64_t xw_q16 = muldiv(window, (int64_t)1 << 24, period_q8); /* W / T */
    const int64_t denominator = ((int64_t)1 << 30) - exp_neg_q30(xw_q16);
    const int64_t g_q30 = denominator > 0 ? muldiv(xw_q16 << 14, (int64_t)1 << 30, denominator) : (int64_t)1 << 30;
    const int64_t xd_q16 = muldiv(s->d_half[side][i], (int64_t)1 << 23, period_q8); /* d / T */
    const int64_t factor_q30 = (g_q30 * exp_neg_q30(xd_q16)) >> 30; /* g exp(-d / T), at most about 2 */
    y_reset = muldiv(s->window_sum[side][i], factor_q30, window << 30);
    timing = muldiv((int64_t)magnitude(y_reset), 128 * 148, period_q8 * 256);
  }
  *sigma = hypot64(s->sigma_w[side][i], timing);
  return level - y_reset;
}

static void add_y(fst_state* s, int64_t y) {
  if (s->run > 0) {
    s->abs_diff += (int64_t)(magnitude(y - s->previous_y) / (uint64_t)s->taus_per_output);
    ++s->diff_n;
  }
  s->previous_y = y;
  s->partial += y;
  ++s->run;
  if (++s->partial_n < s->block_len) return;
  s->blocks[s->block_count++] = s->partial;
  s->partial = 0;
  s->partial_n = 0;
  if (s->block_count == FST_BLOCKS) { /* halve the resolution: pairs merged, blocks twice as long */
    for (uint32_t i = 0; i < FST_BLOCKS / 2; ++i) s->blocks[i] = s->blocks[2 * i] + s->blocks[2 * i + 1];
    for (uint32_t i = FST_BLOCKS / 2; i < FST_BLOCKS; ++i) s->blocks[i] = 0;
    s->block_count = FST_BLOCKS / 2;
    s->block_len *= 2;
  }
}

/* Mean, its standard error (sem) and the reported uncertainty of the readings of one side. */
static void side_statistics(const fst_state* s, int side, int64_t* mean, int64_t* sem, int64_t* uncertainty) {
  const int n = s->count[side];
  const int64_t period_q8 = pooled_period_q8(s);
  int64_t r[FST_MAX_READINGS] = {0};
  int64_t sigma_sum = 0;
  for (int i = 0; i < n; ++i) {
    int64_t sigma = 0;
    r[i] = edge(s, side, i, period_q8, &sigma);
    sigma_sum += sigma;
  }
  int64_t dev_sum = 0;
  int64_t dev_max = 0;
  for (int i = 0; i < n; ++i) {
    const int64_t d = r[i] - r[0];
    dev_sum += d;
    if ((int64_t)magnitude(d) > dev_max) dev_max = (int64_t)magnitude(d);
  }
  *mean = r[0] + dev_sum / n;
  const int64_t window_sem = muldiv(sigma_sum / n, 256, (int64_t)isqrt64((uint64_t)n << 16));
  if (n < 2) {
    *sem = window_sem;
    *uncertainty = muldiv(window_sem, 258, 100) + 1;
    return;
  }
  int shift = 0;
  while ((dev_max >> shift) > ((int64_t)1 << 28)) ++shift;
  uint64_t squares = 0;
  const int64_t centre = dev_sum / n;
  for (int i = 0; i < n; ++i) {
    const int64_t d = (r[i] - r[0] - centre) >> shift;
    squares += (uint64_t)(d * d);
  }
  const int64_t sd = (int64_t)isqrt64(squares / (uint64_t)(n - 1)) << shift;
  const int64_t empirical = muldiv(sd, 256, (int64_t)isqrt64((uint64_t)n << 16));
  *sem = empirical > window_sem ? empirical : window_sem;
  const int64_t expanded = muldiv(empirical, kStudent995[n - 1], 100);
  const int64_t floor = muldiv(window_sem, 258, 100);
  *uncertainty = (expanded > floor ? expanded : floor) + 1;
}

static void finish(fst_state* s) {
  int64_t sem = 0;
  for (int side = 0; side < 2; ++side) side_statistics(s, side, &s->edge[side], &sem, &s->uncertainty[side]);
  s->period_q8 = pooled_period_q8(s);
  const int64_t half = (s->edge[0] - s->edge[1]) / 2;
  if (half <= 0) s->quality |= FST_Q_ORDER;
  if (10 * s->uncertainty[0] > half || 10 * s->uncertainty[1] > half) s->quality |= FST_Q_UNRESOLVED;
  s->state = FST_DONE;
  s->level = 0;
}

/* After a reading on the current side: enough of them? Then the other side, or the end. */
static void next_step(fst_state* s) {
  const int side = s->side;
  const uint32_t n = s->count[side];
  int64_t mean = 0, sem = 0, uncertainty = 0;
  side_statistics(s, side, &mean, &sem, &uncertainty);
  const int64_t target = (s->hi - s->lo) / 500;
  const int clear = n >= 1 && 4 * sem <= target && n < 2;
  const int settled = n >= 3 && sem <= target;
  if (!clear && !settled && n < s->max_readings) return;
  if (!clear && !settled) s->quality |= FST_Q_NOISY;
  if (side == 1) {
    finish(s);
    return;
  }
  s->side = 1;
  s->level = s->lo;
  s->end_periods = 0;
  start_run(s);
}

int64_t fst_output_period(fst_state* s, int64_t output_sum, uint32_t resets) {
  if (s->state != FST_RUNNING) return 0;
  ++s->periods;
  ++s->end_periods;
  /* The period that ends now ran at the word before START (the word returned now applies from the next one). */
  if (s->periods == 1) return s->level;
  if (resets > 0) {
    const int side = s->side;
    if (s->run >= FST_MIN_RUN && s->count[side] < FST_MAX_READINGS && take_reading(s, side, s->count[side])) {
      ++s->count[side];
      start_run(s);
      next_step(s);
      if (s->state != FST_RUNNING) return s->level;
    } else {
      start_run(s);
    }
  } else {
    add_y(s, scaled_output(s, output_sum));
  }
  if (s->end_periods >= s->max_periods) {
    s->quality |= FST_Q_TIMEOUT;
    s->state = FST_FAILED;
    s->level = 0;
  }
  return s->level;
}

static size_t reply(uint8_t* out, size_t cap, uint8_t command, uint8_t code, size_t n) {
  if (cap < 3 + n) {
    if (cap < 3) return 0;
    code = FST_NAK_SPACE;
    n = 0;
  }
  out[0] = (uint8_t)(command | FST_REPLY_FLAG);
  out[1] = code;
  out[2] = (uint8_t)n;
  return 3 + n;
}

size_t fst_command(fst_state* s, const uint8_t* in, size_t n, uint8_t* out, size_t cap) {
  if (n < 1) return reply(out, cap, 0, FST_NAK_LENGTH, 0);
  const uint8_t command = in[0];
  switch (command) {
    case FST_CMD_START: {
      if (n != 17) return reply(out, cap, command, FST_NAK_LENGTH, 0);
      if (s->state == FST_RUNNING) return reply(out, cap, command, FST_NAK_BUSY, 0);
      const int64_t lo = get64(in + 1), hi = get64(in + 9);
      if (!(lo < hi)) return reply(out, cap, command, FST_NAK_RANGE, 0);
      if (cap < 3) return 0;
      fst_config c = {s->taus_per_output, s->sum_shift, s->max_periods, s->max_readings};
      fst_init(s, &c);
      s->lo = lo;
      s->hi = hi;
      s->level = hi;
      s->side = 0;
      s->state = FST_RUNNING;
      start_run(s);
      return reply(out, cap, command, FST_ACK, 0);
    }
    case FST_CMD_STATUS: {
      if (n != 1) return reply(out, cap, command, FST_NAK_LENGTH, 0);
      const size_t len = reply(out, cap, command, FST_ACK, FST_STATUS_SIZE);
      if (len != 3 + FST_STATUS_SIZE) return len;
      out[3] = s->state;
      out[4] = s->side;
      out[5] = s->count[0];
      out[6] = s->count[1];
      put32(out + 7, s->periods);
      return len;
    }
    case FST_CMD_RESULT: {
      if (n != 1) return reply(out, cap, command, FST_NAK_LENGTH, 0);
      if (s->state != FST_DONE && s->state != FST_FAILED) return reply(out, cap, command, FST_NAK_NO_RESULT, 0);
      const size_t len = reply(out, cap, command, FST_ACK, FST_RESULT_SIZE);
      if (len != 3 + FST_RESULT_SIZE) return len;
      uint8_t* p = out + 3;
      put64(p, s->edge[1]);
      put64(p + 8, s->edge[0]);
      put64(p + 16, s->edge[1] + (s->edge[0] - s->edge[1]) / 2);
      put64(p + 24, s->uncertainty[1]);
      put64(p + 32, s->uncertainty[0]);
      put64(p + 40, s->period_q8);
      p[48] = s->quality;
      p[49] = s->count[1];
      p[50] = s->count[0];
      p[51] = s->state;
      put32(p + 52, s->periods);
      return len;
    }
    case FST_CMD_ABORT:
      if (n != 1) return reply(out, cap, command, FST_NAK_LENGTH, 0);
      if (s->state == FST_RUNNING) {
        s->state = FST_ABORTED;
        s->level = 0;
      }
      return reply(out, cap, command, FST_ACK, 0);
    default:
      return reply(out, cap, command, FST_NAK_UNKNOWN, 0);
  }
}
