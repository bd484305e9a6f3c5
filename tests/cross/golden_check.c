/* golden_check.c — the golden-vector check as a target program, compiled once per scalar
 * (golden_scalar.h) against the host-generated golden_vectors_<s>.h.
 *
 * Runs every scenario through the public C API (golden_run.c), compares q_OB and omega_BN_B at each
 * checkpoint with the host's, prints one line per scenario with the largest differences and their
 * tolerances, and a digest of every C API read-out (a second run must print the same). On bare metal
 * (GOLDEN_MEASURE_STACK) it also measures the stack one step takes, by painting the free stack.
 * Exit status: 0 when everything is within tolerance (and the stack within GOLDEN_STACK_LIMIT, when
 * given; GOLDEN_STACK_GOAL is only reported), 1 otherwise. Numbers are formatted here, in the target's scalar, for display only. */
#include "console.h"
#include "golden_scalar.h"

#if defined(GOLDEN_SCALAR_FLOAT)
#include "golden_vectors_f.h"
#else
#include "golden_vectors_d.h"
#endif

#ifndef GOLDEN_TARGET_NAME
#define GOLDEN_TARGET_NAME "target"
#endif

#define R(x) ((golden_real)(x))

/* A line of output being assembled. */
typedef struct line {
  char text[200];
  unsigned len;
} line;

/* Appends s (truncated at the buffer's end). */
static void put(line* b, const char* s) {
  while (*s != '\0' && b->len + 1u < sizeof b->text) b->text[b->len++] = *s++;
  b->text[b->len] = '\0';
}

/* Appends s padded with spaces to `width` characters. */
static void put_padded(line* b, const char* s, unsigned width) {
  const unsigned start = b->len;
  put(b, s);
  while (b->len < start + width) put(b, " ");
}

/* Appends v in decimal. */
static void put_u32(line* b, uint32_t v) {
  char d[11];
  int n = 0;
  do {
    d[n++] = (char)('0' + v % 10u);
    v /= 10u;
  } while (v != 0u);
  char s[2] = {0, 0};
  while (n > 0) {
    s[0] = d[--n];
    put(b, s);
  }
}

/* Appends v as 0x followed by 8 hex digits. */
static void put_hex32(line* b, uint32_t v) {
  static const char digits[] = "0123456789abcdef";
  char s[11] = "0x";
  for (int i = 0; i < 8; ++i) s[2 + i] = digits[(v >> (28 - 4 * i)) & 0xFu];
  s[10] = '\0';
  put(b, s);
}

/* Appends x as d.ddde±XX (4 significant digits). */
static void put_sci(line* b, golden_real x) {
  if (x != x) {
    put(b, "nan");
    return;
  }
  if (x < R(0)) {
    put(b, "-");
    x = -x;
  }
  if (x - x != R(0)) {
    put(b, "inf");
    return;
  }
  int e = 0;
  if (x != R(0)) {
    while (x >= R(10)) {
      x /= R(10);
      ++e;
    }
    while (x < R(1)) {
      x *= R(10);
      --e;
    }
  }
  uint32_t m = (uint32_t)(x * R(1000) + R(0.5));
  if (m >= 10000u) {
    m /= 10u;
    ++e;
  }
  char s[11] = {(char)('0' + m / 1000u), '.', (char)('0' + m / 100u % 10u), (char)('0' + m / 10u % 10u),
                (char)('0' + m % 10u), 'e', e < 0 ? '-' : '+', 0, 0, 0, 0};
  const unsigned ae = (unsigned)(e < 0 ? -e : e);
  s[7] = (char)('0' + ae / 10u % 10u);
  s[8] = (char)('0' + ae % 10u);
  put(b, s);
}

/* Ends the line, writes it to the console and empties the buffer. */
static void flush(line* b) {
  put(b, "\n");
  console_write(b->text);
  b->len = 0;
  b->text[0] = '\0';
}

/* |a − b| without libm. */
static golden_real abs_diff(golden_real a, golden_real b) { return a > b ? a - b : b - a; }

/* Largest component difference over the checkpoints, of the quaternion (rate == 0) or the rate. */
static golden_real max_diff(const golden_state* got, const golden_state* expected, int rate) {
  golden_real m = R(0);
  for (int k = 0; k < GOLDEN_CHECKPOINTS; ++k) {
    for (int j = 0; j < (rate ? 3 : 4); ++j) {
      const golden_real d = rate ? abs_diff(got[k].omega_BN_B[j], expected[k].omega_BN_B[j])
                                 : abs_diff(got[k].q_OB[j], expected[k].q_OB[j]);
      if (!(d <= m)) m = d; /* NaN propagates */
    }
  }
  return m;
}

#if defined(GOLDEN_MEASURE_STACK)
enum { PAINT_WORDS = 1024u };               /* 4 KiB painted below the caller's stack pointer */
static const uint32_t kPaint = 0xC5A3C5A3u; /* pattern a step is unlikely to write */
extern uint32_t __stack_limit[];            /* mps2.ld */

/* Bytes of stack one attsim step takes: paints the free stack, steps once, finds the lowest word written.
 * Writing below the stack pointer is safe here: bare metal, no interrupts enabled. */
__attribute__((noinline)) static uint32_t step_stack_bytes(golden_sim* sim) {
  uint32_t* sp;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  volatile uint32_t* const low = sp - PAINT_WORDS;
  if ((uint32_t*)low < __stack_limit) return UINT32_MAX;
  for (volatile uint32_t* p = low; p < sp; ++p) *p = kPaint;
  if (GOLDEN_S(attsim_step)(sim, 1u) != ATTSIM_OK) return UINT32_MAX;
  volatile uint32_t* p = low;
  while (p < sp && *p == kPaint) ++p;
  return (uint32_t)(sp - (uint32_t*)p) * 4u;
}

/* Stack of the first step of scenario i; UINT32_MAX if it cannot be set up. */
static uint32_t scenario_step_stack(int i) {
  static golden_sim sim;
  golden_params p;
  if (GOLDEN_S(golden_scenario)(i, &p) != 0 || GOLDEN_S(attsim_init)(&sim, &p) != ATTSIM_OK) return UINT32_MAX;
  return step_stack_bytes(&sim);
}
#endif

int main(void) {
  static const char* const names[] = GOLDEN_SCENARIO_NAMES;
  static golden_state got[GOLDEN_CHECKPOINTS];
  line b = {{0}, 0};
  uint32_t digest = GOLDEN_DIGEST_INIT;
  unsigned failures = 0;

  put(&b, "attsim golden check on " GOLDEN_TARGET_NAME ", " GOLDEN_SCALAR_NAME ": ");
  put_u32(&b, GOLDEN_SCENARIO_COUNT);
  put(&b, " scenarios x ");
  put_u32(&b, GOLDEN_CHECKPOINTS);
  put(&b, " checkpoints x ");
  put_u32(&b, GOLDEN_STEPS_PER_CHECKPOINT);
  put(&b, " steps, |target - host| (tolerance)");
  flush(&b);
#if defined(GOLDEN_MEASURE_STACK)
  uint32_t stack = 0;
#endif
  for (int i = 0; i < GOLDEN_SCENARIO_COUNT; ++i) {
    put(&b, "  ");
    put_padded(&b, names[i], 18);
#if defined(GOLDEN_MEASURE_STACK)
    const uint32_t used = scenario_step_stack(i);
    if (used > stack) stack = used;
#endif
    const attsim_status s = GOLDEN_S(golden_run)(i, 0u, 0u, got, &digest);
    if (s != ATTSIM_OK) {
      put(&b, "C API error ");
      put(&b, attsim_status_name(s));
      put(&b, "  FAIL");
      flush(&b);
      ++failures;
      continue;
    }
    const golden_real dq = max_diff(got, golden_expected[i], 0);
    const golden_real dw = max_diff(got, golden_expected[i], 1);
    const int ok = dq <= golden_tolerances[i].q_OB && dw <= golden_tolerances[i].omega_BN_B;
    put(&b, "q ");
    put_sci(&b, dq);
    put(&b, " (");
    put_sci(&b, golden_tolerances[i].q_OB);
    put(&b, ")  w ");
    put_sci(&b, dw);
    put(&b, " (");
    put_sci(&b, golden_tolerances[i].omega_BN_B);
    put(&b, ok ? ")  ok" : ")  FAIL");
    if (ok && dq == R(0) && dw == R(0)) put(&b, ", bit-identical");
#if defined(GOLDEN_MEASURE_STACK)
    put(&b, "  stack ");
    put_u32(&b, used);
    put(&b, " B");
#endif
    flush(&b);
    failures += ok ? 0u : 1u;
  }

#if defined(GOLDEN_MEASURE_STACK)
  put(&b, "stack of one step (painted, all scenarios): ");
  put_u32(&b, stack);
  put(&b, " B");
#if defined(GOLDEN_STACK_GOAL)
  put(&b, stack > GOLDEN_STACK_GOAL ? ", goal " : ", within the goal of ");
  put_u32(&b, GOLDEN_STACK_GOAL);
  put(&b, stack > GOLDEN_STACK_GOAL ? " B not met" : " B");
#endif
#if defined(GOLDEN_STACK_LIMIT)
  put(&b, ", limit ");
  put_u32(&b, GOLDEN_STACK_LIMIT);
  put(&b, " B");
  if (stack > GOLDEN_STACK_LIMIT) {
    put(&b, "  FAIL");
    ++failures;
  }
#endif
  flush(&b);
#endif

  put(&b, "digest ");
  put_hex32(&b, digest);
  put(&b, digest == GOLDEN_HOST_DIGEST ? " (bit-identical to the host)" : " (host ");
  if (digest != GOLDEN_HOST_DIGEST) {
    put_hex32(&b, GOLDEN_HOST_DIGEST);
    put(&b, ")");
  }
  flush(&b);
  put(&b, failures == 0u ? "PASS" : "FAIL: ");
  if (failures != 0u) {
    put_u32(&b, failures);
    put(&b, " check(s) out of tolerance");
  }
  flush(&b);
  return failures == 0u ? 0 : 1;
}
