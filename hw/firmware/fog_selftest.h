/* The dead-band self-test as the gyro's processor runs it (docs/hardware.md): the calibration command of the seed
 * paper, C11, freestanding. Integer arithmetic only (no float: it builds with -mgeneral-regs-only), no heap, nothing
 * beyond <stdint.h> and <stddef.h>; all of its state is one fst_state of FST_STATE_SIZE bytes that the caller owns.
 *
 * Its inputs, once per output period of M transit times (fst_output_period): the gyro loop's output sum S (the sum
 * of the feedback steps over the period, in the FPGA's register units) and the count of 2 pi ramp resets in the
 * period. Its output: the injector's rate word W (DAC LSB per tau, 32 fraction bits: hw/rtl's WORD_LO/WORD_HI) for
 * the next period. The output rate in rate-word units is y = -S 2^sum_shift / M, the unit of W (an injected W reads
 * y = W outside the band).
 *
 * The procedure, for each edge (upper first): hold W at that end of the range [lo, hi] (outside the band). The ramp
 * then moves toward the fixed point of W, and the level whose fixed point it sits at now is
 *     x(t) = W - y(t)                       (the output tells where the ramp is: y = W + e(R) / K_s, in rate units)
 * It resets when the ramp reaches the end of its range, where e(R) is extreme: there x equals the band's edge, for
 * any monotonic e(R) and any reset architecture. So each reset that ends a run of at least FST_MIN_RUN periods at
 * one level is a reading of the edge: x extrapolated to the reset from the run's own exponential (for a linear e(R),
 * y = A exp(-t / T)), read from the sums S1, S2 of y over the run's first and last halves (W periods each, Delta apart):
 *     T = Delta / ln(S1 / S2),    y(t_reset) = S2 exp(-d / T) / (T (1 - exp(-W / T)))
 * with d the reset's time after the last half's start (mid-period), T pooled over all readings (their mean).
 * T = tau / k is reported (in output periods, 8 fraction bits). A reset within FST_MIN_RUN periods of the level
 * change or of the last reset (a wrap through the range's other end, in the wrap and centered architectures) starts
 * a new run and gives no reading. Readings repeat at the same level (each sawtooth cycle gives one) until their
 * standard error is below (hi - lo) / 500, 1 % of the half width of the default range +-2.5 h, or max_readings.
 * Uncertainty (about 99 %): t_0.995(n-1) s / sqrt(n) over n >= 2 readings (s their sd), and at least
 * 2.58 sigma_w / sqrt(n), sigma_w the window's own noise (from the mean absolute difference of successive outputs,
 * sqrt(pi)/2 E|dy|, with the reset's timing within its period). */
#ifndef FOG_SELFTEST_H
#define FOG_SELFTEST_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Command bytes: a request is one command byte and its payload. */
#define FST_CMD_START 0x01u  /* payload: lo, hi (int64 little-endian rate words, lo < hi): 16 bytes */
#define FST_CMD_STATUS 0x02u /* no payload */
#define FST_CMD_RESULT 0x03u /* no payload */
#define FST_CMD_ABORT 0x04u  /* no payload */
/* A response: [command | 0x80] [code] [n] [n payload bytes]. */
#define FST_REPLY_FLAG 0x80u
#define FST_ACK 0x00u
#define FST_NAK_UNKNOWN 0x01u   /* unknown command */
#define FST_NAK_LENGTH 0x02u    /* wrong payload length */
#define FST_NAK_BUSY 0x03u      /* START while running */
#define FST_NAK_RANGE 0x04u     /* START with lo >= hi */
#define FST_NAK_NO_RESULT 0x05u /* RESULT before the run is done */
#define FST_NAK_SPACE 0x06u     /* the output buffer is too small for the reply */

/* States (STATUS byte 0). */
#define FST_IDLE 0u
#define FST_RUNNING 1u
#define FST_DONE 2u
#define FST_ABORTED 3u
#define FST_FAILED 4u

/* Quality flags (RESULT), 0 = both edges resolved. */
#define FST_Q_NOISY 0x01u      /* max_readings reached before the standard error target */
#define FST_Q_UNRESOLVED 0x02u /* an edge's uncertainty exceeds a tenth of the half width */
#define FST_Q_TIMEOUT 0x04u    /* no reset at an end within max_periods: the band reaches past the range */
#define FST_Q_ORDER 0x08u      /* lower edge not below the upper one */

#define FST_MAX_READINGS 16
#define FST_BLOCKS 32
#define FST_MIN_RUN 8

/* Sizes of the replies' payloads. */
#define FST_STATUS_SIZE 8
#define FST_RESULT_SIZE 56

typedef struct {
  int32_t taus_per_output; /* M >= 1 */
  int32_t sum_shift;       /* rate-word units per unit of S: 2^sum_shift (e.g. N - 16 for 2 pi = 2^48, N-bit DAC) */
  uint32_t max_periods;    /* at most this many output periods at one end of the range */
  uint32_t max_readings;   /* readings per edge, 1 .. FST_MAX_READINGS */
} fst_config;

/* All the firmware's state; the fields are its own (read them through RESULT/STATUS). Sizes are fixed (int64 first,
 * then 32-bit, then bytes, padded to 8), so sizeof is FST_STATE_SIZE on every ABI with 8-byte-or-less alignment. */
typedef struct {
  int64_t lo, hi, level;
  int64_t blocks[FST_BLOCKS]; /* sums of y M over blocks of block_len periods of the current run */
  int64_t partial;            /* the block being filled */
  int64_t previous_y;         /* y M of the last period */
  int64_t abs_diff;           /* sum of |y_n - y_(n-1)| (rate-word units) over the run */
  /* Per side (0 upper, 1 lower) and reading: S2, W, d (half periods), the run's T (Q8 periods), sigma_w. */
  int64_t window_sum[2][FST_MAX_READINGS];
  int64_t window[2][FST_MAX_READINGS];
  int64_t d_half[2][FST_MAX_READINGS];
  int64_t run_period_q8[2][FST_MAX_READINGS];
  int64_t sigma_w[2][FST_MAX_READINGS];
  int64_t edge[2], uncertainty[2], period_q8;
  int32_t taus_per_output, sum_shift;
  uint32_t max_periods, max_readings;
  uint32_t periods;     /* output periods since START */
  uint32_t end_periods; /* output periods at the current end */
  uint32_t run;         /* periods of the current run */
  uint32_t block_len, partial_n, block_count, diff_n;
  uint32_t reserved;
  uint8_t state, side, quality, count[2];
  uint8_t pad[3];
} fst_state;

#define FST_STATE_SIZE 1680

void fst_init(fst_state* s, const fst_config* config);
/* Handles one request of n bytes; writes the response to out (capacity cap) and returns its length. */
size_t fst_command(fst_state* s, const uint8_t* in, size_t n, uint8_t* out, size_t cap);
/* One output period: its sum S and reset count; returns the rate word for the next period (0 when not running). */
int64_t fst_output_period(fst_state* s, int64_t output_sum, uint32_t resets);

#ifdef __cplusplus
}
#endif

#endif
