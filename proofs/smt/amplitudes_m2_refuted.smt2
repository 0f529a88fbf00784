; The unequal-amplitude claim at the end of §4.1.2 (claim 3), m = 2: "the minimum stays within r_c of
; A, B and C" with unequal amplitudes, on the lemma's own hypotheses (|AB|, |BC| <= r_c). Weighted
; centroid as in amplitudes_m2_all_sides.smt2, but A-C unconstrained. Negated for C's range.
; Expected: sat — the model is a counterexample, so the claim is refuted.
(set-logic QF_NRA)
(declare-const ax Real) (declare-const ay Real) (declare-const cx Real) (declare-const cy Real)
(declare-const wa Real) (declare-const wc Real)
(define-fun sq ((x Real) (y Real)) Real (+ (* x x) (* y y)))
(assert (and (> wa 0.0) (> wc 0.0) (< (+ wa wc) 1.0)))
(define-fun px () Real (+ (* wa ax) (* wc cx)))
(define-fun py () Real (+ (* wa ay) (* wc cy)))
(assert (<= (sq ax ay) 1.0))
(assert (<= (sq cx cy) 1.0))
(assert (> (sq (- px cx) (- py cy)) 1.0))
(check-sat)
(get-model)
