"""Per-seed agreement counts against a noise floor (docs/quasi-static-start.md,
"How sure the miss is").

Usage: agreement_test.py K1 N1 K2 N2 [NEED OF]

Fisher's exact test, two-sided, of K1 agreeing seeds out of N1 (the start
against the full run) against K2 out of N2 (two full runs against each
other), and, with NEED OF, the probability that a method agreeing per seed
at rate K1/N1 and at rate K2/N2 scores at least NEED of OF seeds (binomial).
"""
import sys
from math import comb


def fisher_two_sided(k1, n1, k2, n2):
    total = k1 + k2

    def p(x):
        return comb(n1, x) * comb(n2, total - x) / comb(n1 + n2, total)

    observed = p(k1)
    support = range(max(0, total - n2), min(total, n1) + 1)
    return sum(p(x) for x in support if p(x) <= observed * (1 + 1e-9))


def at_least(need, of, rate):
    return sum(comb(of, k) * rate**k * (1 - rate) ** (of - k) for k in range(need, of + 1))


def main(argv):
    if len(argv) not in (5, 7):
        sys.exit(__doc__)
    k1, n1, k2, n2 = (int(a) for a in argv[1:5])
    print(f"Fisher exact, two-sided: {k1}/{n1} against {k2}/{n2}: p = {fisher_two_sided(k1, n1, k2, n2):.2f}")
    if len(argv) == 7:
        need, of = int(argv[5]), int(argv[6])
        for k, n in ((k1, n1), (k2, n2)):
            print(f"P(at least {need} of {of} | rate {k / n:.2f}) = {at_least(need, of, k / n):.2f}")


if __name__ == "__main__":
    main(sys.argv)
