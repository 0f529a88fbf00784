; The admissible amplitude range can be a single point (claim 3), m = 2: on the collinear triplet
; A = (-1, 0), B = (0, 0), C = (1, 0) with r_c = 1 (the lemma's hypotheses with equality), the minimum is
; within r_c of A, B and C only when a_A = a_C. Negated. Expected: unsat.
(set-logic QF_NRA)
(declare-const wa Real) (declare-const wb Real) (declare-const wc Real)
(declare-const px Real)
(assert (and (> wa 0.0) (> wb 0.0) (> wc 0.0)))
(assert (= (* (+ wa wb wc) px) (- wc wa)))                 ; the weighted centroid (y = 0)
(assert (<= (* (+ px 1.0) (+ px 1.0)) 1.0))               ; within r_c of A
(assert (<= (* (- px 1.0) (- px 1.0)) 1.0))               ; within r_c of C
(assert (not (= wa wc)))
(check-sat)
