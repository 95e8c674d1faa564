#pragma once
// Definitions of QpSolver<NMax, MMax>; include in exactly one .cpp per capacity and
// instantiate there (core/src/qp/qp_solver_<N>.cpp do <8,16>, <40,64>, <64,128>).
//
// Goldfarb & Idnani, "A numerically stable dual method for solving strictly convex
// quadratic programs", Math. Programming 27 (1983). Notation: constraint c with sign s
// reads n_c' x >= b_c (s = +1: a' x >= lower; s = -1: -a' x >= -upper); J = L^-T Q,
// J' N = [R; 0] for the active normals N; primal step z = J2 J2' n_p, dual step
// r = R^-1 J1' n_p.
//
// The definitions are split by stage (issue 20), included here in the order of the solve:
//   qp_solver_factor.hpp      kernels, H = L L', J = L^-T Q and the op list, blocked set-up
//   qp_solver_active_set.hpp  the working set: add, drop, most violated, most negative
//   qp_solver_crash.hpp       the crash start of a cold solve
//   qp_solver_dual.hpp        solve(): the dual iteration, finish(), remember()

#include "ramo/core/qp/qp_solver_factor.hpp"
#include "ramo/core/qp/qp_solver_active_set.hpp"
#include "ramo/core/qp/qp_solver_crash.hpp"
#include "ramo/core/qp/qp_solver_dual.hpp"
