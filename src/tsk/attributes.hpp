// tsk/attributes.hpp — where the compiler puts code: out of line, and optimised for size.
//
// Code size matters on the targets this library is for. TSK_COLD marks what runs rarely — the
// builders and validation, run once before a loop, and rare arithmetic paths — so GCC and clang
// optimise it for size and keep it out of the hot code; TSK_NOINLINE keeps large paths out of
// line so that the inlined common case stays small. Neither changes a result.
#ifndef TSK_ATTRIBUTES_HPP
#define TSK_ATTRIBUTES_HPP

#if defined(__GNUC__)
#define TSK_COLD __attribute__((cold, noinline))
#define TSK_NOINLINE __attribute__((noinline))
#else
#define TSK_COLD
#define TSK_NOINLINE
#endif

#endif  // TSK_ATTRIBUTES_HPP
