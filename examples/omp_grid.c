/* A design-study grid of 10^5 sections solved serially and then in parallel
   with OpenMP: the library keeps no state, so each thread simply calls it.
   Build with -fopenmp to get the parallel run (make bench does); without it
   the pragma is compiled out and both runs are serial. */
#define _POSIX_C_SOURCE 200809L
#define FLUTTER_IMPLEMENTATION
#include "flutter.h"
#include <stdio.h>
#include <time.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#define NA 10
#define NX 10
#define NM 25
#define NS 40
#define N (NA * NX * NM * NS)

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static flutter_section grid_section(long i)
{
    flutter_section s;
    int is = (int)(i % NS), im = (int)(i / NS % NM), ix = (int)(i / (NS * NM) % NX), ia = (int)(i / (NS * NM * NX));
    s.a = -0.5 + 0.08 * ia;
    s.e = s.a + 0.02 + 0.04 * ix;
    s.mu = 5.0 + 4.0 * im;
    s.r2 = (s.e - s.a) * (s.e - s.a) + 0.25;
    s.sigma = 0.1 + 0.03 * is;
    return s;
}

static double speed_serial[N], speed_parallel[N];

int main(void)
{
    long i, differ = 0;
    double t0, ts, tp;
#ifdef _OPENMP
    int threads = 1;
#endif
    t0 = now();
    for (i = 0; i < N; ++i) {
        flutter_section s = grid_section(i);
        flutter_point p;
        speed_serial[i] = flutter_k_method(&s, NULL, &p) == FLUTTER_OK ? p.speed : 0.0;
    }
    ts = now() - t0;
    t0 = now();
#ifdef _OPENMP
#pragma omp parallel for schedule(dynamic, 256)
#endif
    for (i = 0; i < N; ++i) {
        flutter_section s = grid_section(i);
        flutter_point p;
        speed_parallel[i] = flutter_k_method(&s, NULL, &p) == FLUTTER_OK ? p.speed : 0.0;
    }
    tp = now() - t0;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    for (i = 0; i < N; ++i) differ += speed_serial[i] != speed_parallel[i];
#ifdef _OPENMP
    printf("%d sections: serial %.3f s (%.2f us each), %d thread(s) %.3f s, speed-up %.2f, %ld results differ\n",
           N, ts, ts / N * 1e6, threads, tp, ts / tp, differ);
#else
    printf("%d sections: serial %.3f s (%.2f us each); built without OpenMP, so the second pass ran serially too "
           "(%.3f s; build with -fopenmp for the parallel one), %ld results differ\n",
           N, ts, ts / N * 1e6, tp, differ);
#endif
    return differ != 0;
}
