/* insn_count_plugin.c — a qemu TCG plugin counting the guest instructions executed between marks.
 *
 * Every guest instruction increments one 64-bit counter (an inline add, so the count is exact and the
 * same on every run). Each execution of the first instruction of the function named by `mark=`
 * (default attsim_bench_mark) records the counter; at exit the plugin prints one line per mark,
 *   "attsim-insn-mark <index> <instructions executed before this mark>",
 * and the image's own output says what each interval between two marks held (host/bench/target).
 * Load: qemu-system-arm ... -plugin libattsim_insn_count.so[,mark=NAME] -d plugin -D LOGFILE
 *
 * Debian's qemu 7.2 loads plugins but ships no qemu-plugin.h, so the few declarations of qemu's plugin
 * C API (version 1) this file uses are written out below, from qemu's documentation of that API. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* --- qemu plugin API, version 1 (the subset used here) --- */
typedef uint64_t qemu_plugin_id_t;
typedef struct qemu_info_t qemu_info_t; /* opaque here: nothing of it is read */
struct qemu_plugin_tb;
struct qemu_plugin_insn;
enum qemu_plugin_cb_flags { QEMU_PLUGIN_CB_NO_REGS, QEMU_PLUGIN_CB_R_REGS, QEMU_PLUGIN_CB_RW_REGS };
enum qemu_plugin_op { QEMU_PLUGIN_INLINE_ADD_U64 };
typedef void (*qemu_plugin_udata_cb_t)(qemu_plugin_id_t id, void* userdata);
typedef void (*qemu_plugin_vcpu_udata_cb_t)(unsigned int vcpu_index, void* userdata);
typedef void (*qemu_plugin_vcpu_tb_trans_cb_t)(qemu_plugin_id_t id, struct qemu_plugin_tb* tb);
void qemu_plugin_register_vcpu_tb_trans_cb(qemu_plugin_id_t id, qemu_plugin_vcpu_tb_trans_cb_t cb);
void qemu_plugin_register_atexit_cb(qemu_plugin_id_t id, qemu_plugin_udata_cb_t cb, void* userdata);
size_t qemu_plugin_tb_n_insns(const struct qemu_plugin_tb* tb);
struct qemu_plugin_insn* qemu_plugin_tb_get_insn(const struct qemu_plugin_tb* tb, size_t idx);
uint64_t qemu_plugin_insn_vaddr(const struct qemu_plugin_insn* insn);
const char* qemu_plugin_insn_symbol(const struct qemu_plugin_insn* insn);
void qemu_plugin_register_vcpu_insn_exec_inline(struct qemu_plugin_insn* insn, enum qemu_plugin_op op, void* ptr,
                                                uint64_t imm);
void qemu_plugin_register_vcpu_insn_exec_cb(struct qemu_plugin_insn* insn, qemu_plugin_vcpu_udata_cb_t cb,
                                            enum qemu_plugin_cb_flags flags, void* userdata);
void qemu_plugin_outs(const char* string);
#define ATTSIM_PLUGIN_EXPORT __attribute__((visibility("default")))
/* --- end of the API subset --- */

ATTSIM_PLUGIN_EXPORT int qemu_plugin_version = 1; /* the API version this file is written against */

enum { max_marks = 4096 }; /* [-] marks recorded; later ones are counted but not stored */

static uint64_t executed;             /* [-] guest instructions executed so far (single vCPU) */
static uint64_t marks[max_marks];     /* [-] value of `executed` at each mark */
static unsigned mark_count;           /* [-] marks seen */
static char mark_symbol[128] = "attsim_bench_mark"; /* the marker function's name */
static uint64_t mark_vaddr = UINT64_MAX;              /* its entry address, once seen */

/* A mark: the marker function's first instruction is about to execute. */
static void on_mark(unsigned int vcpu_index, void* userdata) {
  (void)vcpu_index;
  (void)userdata;
  if (mark_count < max_marks) marks[mark_count] = executed;
  ++mark_count;
}

/* Translation of a block: count each instruction inline; hook the marker's entry. The entry is the
 * first instruction carrying the marker's symbol that is seen (a call always enters at the start). */
static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb* tb) {
  (void)id;
  const size_t n = qemu_plugin_tb_n_insns(tb);
  for (size_t i = 0; i < n; ++i) {
    struct qemu_plugin_insn* insn = qemu_plugin_tb_get_insn(tb, i);
    qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &executed, 1);
    const uint64_t vaddr = qemu_plugin_insn_vaddr(insn);
    if (mark_vaddr == UINT64_MAX) {
      const char* symbol = qemu_plugin_insn_symbol(insn);
      if (symbol != NULL && strcmp(symbol, mark_symbol) == 0) mark_vaddr = vaddr;
    }
    if (vaddr == mark_vaddr) qemu_plugin_register_vcpu_insn_exec_cb(insn, on_mark, QEMU_PLUGIN_CB_NO_REGS, NULL);
  }
}

/* Exit: one line per mark, then the total. */
static void on_exit_report(qemu_plugin_id_t id, void* userdata) {
  (void)id;
  (void)userdata;
  char line[96];
  const unsigned stored = mark_count < max_marks ? mark_count : max_marks;
  for (unsigned i = 0; i < stored; ++i) {
    snprintf(line, sizeof line, "attsim-insn-mark %u %llu\n", i, (unsigned long long)marks[i]);
    qemu_plugin_outs(line);
  }
  snprintf(line, sizeof line, "attsim-insn-total %u %llu\n", mark_count, (unsigned long long)executed);
  qemu_plugin_outs(line);
}

ATTSIM_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t* info, int argc, char** argv) {
  (void)info;
  for (int i = 0; i < argc; ++i) {
    if (strncmp(argv[i], "mark=", 5) == 0 && strlen(argv[i] + 5) < sizeof mark_symbol) {
      strcpy(mark_symbol, argv[i] + 5);
    } else {
      fprintf(stderr, "attsim_insn_count: unknown argument '%s' (known: mark=SYMBOL)\n", argv[i]);
      return -1;
    }
  }
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
  qemu_plugin_register_atexit_cb(id, on_exit_report, NULL);
  return 0;
}
