// A cyclic (periodic) tridiagonal linear system, solved in O(n): the Thomas algorithm on the
// tridiagonal part with the two corner entries taken back by the Sherman-Morrison formula. The
// implicit axial update of a closed ring layer (belt/ring_axial_implicit.hpp) is such a system.
#pragma once

namespace pushbelt {

// Row i reads  lower[i] x[i-1] + diag[i] x[i] + upper[i] x[i+1] = rhs[i]  with indices modulo n,
// so lower[0] is the entry of x[n-1] in row 0 and upper[n-1] the entry of x[0] in row n-1.
// `scratch` holds 3 n doubles. n >= 3; the matrix must be non-singular, and for the elimination
// without pivoting diagonally dominant (|diag| >= |lower| + |upper| in every row, strict in one).
// rhs and x may be the same array. The arithmetic is a fixed sequence: the same input gives the
// same bits on any thread.
void solve_cyclic_tridiagonal(int n, const double* lower, const double* diag, const double* upper, const double* rhs, double* x,
                              double* scratch);

// `count` systems of the same size n at once, interleaved: entry i of system q sits at
// [i * count + q] of every array (scratch: 3 n count doubles). Each system's elimination is a
// chain of dependent divisions row after row, so one system at a time leaves the core waiting on
// each; side by side the systems' chains overlap (and vectorise). Each system gets the same bits
// as solve_cyclic_tridiagonal gives it alone, whatever `count` and its place among the others.
void solve_cyclic_tridiagonal_interleaved(int n, int count, const double* lower, const double* diag, const double* upper,
                                          const double* rhs, double* x, double* scratch);

}  // namespace pushbelt
