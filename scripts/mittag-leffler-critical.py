#!/usr/bin/env python3
"""The first critical point x_c < 0 of F_n(x) = sum_j x^j / (n j)! on the negative axis and its
value lambda_c = F_n(x_c), n = 1..6, at 30 digits (python3-mpmath): the constants that
tests/test_order_n.cpp holds solver/mittag_leffler.cpp to. Run: python3 scripts/mittag-leffler-critical.py"""
import mpmath as mp
mp.mp.dps=30
def F(n,x): return mp.nsum(lambda j: x**j/mp.factorial(n*j),[0,mp.inf])
def dF(n,x): return mp.nsum(lambda j: j*x**(j-1)/mp.factorial(n*j),[1,mp.inf])
for n in range(1,7):
    if n==1: print(1, 'lambda_c = 0 (asymptotic)'); continue
    # scan negative axis for first sign change of dF
    x=mp.mpf(0); step=mp.mpf('0.01')*(2**n)
    prev=dF(n,x)
    while True:
        x2=x-step; d=dF(n,x2)
        if d*prev<0: break
        x=x2; prev=d
    xc=mp.findroot(lambda y: dF(n,y),(x2+x)/2)
    print(n, 'x_c =', mp.nstr(xc,20), 'lambda_c =', mp.nstr(F(n,xc),20), '|y|=',mp.nstr(abs(xc)**(mp.mpf(1)/n),10))
