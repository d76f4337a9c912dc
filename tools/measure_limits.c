/* This machine's limits for docs/bench.md "The limit": memory write bandwidth
 * (memset of a 256 MB buffer, 1 and N threads) and fp32 peak (10 independent FMA
 * chains in registers, AVX-512 or AVX2 vectors, N threads). Median of 5 each.
 * Build and run: cc -O2 -march=native -ffp-contract=fast -pthread tools/measure_limits.c -o /tmp/limits && /tmp/limits [threads] */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define BYTES (256u << 20)
#define FMA_ITERS 50000000L
#ifdef __AVX512F__
#define LANES 16
#else
#define LANES 8
#endif
typedef float V __attribute__((vector_size(LANES * 4)));
#define BROADCAST(x) ((V){} + (x))

static double now(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return t.tv_sec + t.tv_nsec * 1e-9; }
static int threads = 2;
static char* buffer;

static void* writer(void* arg) {
  size_t i = (size_t)arg, chunk = BYTES / threads;
  memset(buffer + i * chunk, (int)i + 1, chunk);
  return NULL;
}
static void* fma_loop(void* arg) {
  /* 10 independent chains in registers (FMA latency x throughput), vectors of 8 or 16 floats. */
  V m = BROADCAST(1.0000001f), c = BROADCAST(1e-7f);
  V a0 = m, a1 = m + c, a2 = m + 2 * c, a3 = m + 3 * c, a4 = m + 4 * c, a5 = m + 5 * c, a6 = m + 6 * c,
    a7 = m + 7 * c, a8 = m + 8 * c, a9 = m + 9 * c;
  for (long i = 0; i < FMA_ITERS; ++i) {
    a0 = a0 * m + c; a1 = a1 * m + c; a2 = a2 * m + c; a3 = a3 * m + c; a4 = a4 * m + c;
    a5 = a5 * m + c; a6 = a6 * m + c; a7 = a7 * m + c; a8 = a8 * m + c; a9 = a9 * m + c;
  }
  V s = a0 + a1 + a2 + a3 + a4 + a5 + a6 + a7 + a8 + a9;
  *(float*)arg = s[0];
  return NULL;
}
static int cmp(const void* x, const void* y) { double a = *(const double*)x, b = *(const double*)y; return (a > b) - (a < b); }
static double run(void* (*f)(void*), int n, int pass_index) {
  pthread_t t[64]; float sink[64]; double start = now();
  for (int i = 0; i < n; ++i) pthread_create(&t[i], NULL, f, pass_index ? (void*)(size_t)i : (void*)&sink[i]);
  for (int i = 0; i < n; ++i) pthread_join(t[i], NULL);
  return now() - start;
}
int main(int argc, char** argv) {
  if (argc > 1) threads = atoi(argv[1]);
  buffer = aligned_alloc(4096, BYTES);
  memset(buffer, 0, BYTES); /* first touch outside the timing */
  for (int n = 1; n <= threads; n *= 2) {
    double bw[5], fl[5];
    int saved = threads; threads = n;
    for (int r = 0; r < 5; ++r) bw[r] = BYTES / run(writer, n, 1) / 1e9;
    for (int r = 0; r < 5; ++r) fl[r] = (double)n * FMA_ITERS * 10 * LANES * 2 / run(fma_loop, n, 0) / 1e9;
    threads = saved;
    qsort(bw, 5, sizeof bw[0], cmp); qsort(fl, 5, sizeof fl[0], cmp);
    printf("threads %d: write bandwidth %.1f GB/s (min %.1f max %.1f), fp32 FMA peak %.0f GFLOP/s (min %.0f max %.0f)\n",
           n, bw[2], bw[0], bw[4], fl[2], fl[0], fl[4]);
  }
  return 0;
}
