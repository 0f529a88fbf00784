; When the unequal-amplitude claim does hold (claim 3), m = 2: if all three sides are <= r_c, any positive
; amplitudes keep the minimum of Eq. 3.3 within r_c of A, B and C. U(p) = sum w_X |p - X|^2 with
; w = 1/a; its only critical point is the weighted centroid p = wa A + wc C (weights normalised to sum
; 1, B at the origin, r_c = 1). Gram form as in lemma41_m2.smt2 (u = |A|^2, v = |C|^2, t = A.C).
; One negated case per actuator. Expected: unsat x 3.
(set-logic QF_NRA)
(declare-const u Real) (declare-const v Real) (declare-const t Real)
(declare-const wa Real) (declare-const wc Real)
(assert (and (>= u 0.0) (>= v 0.0) (<= (* t t) (* u v))))
(assert (and (> wa 0.0) (> wc 0.0) (< (+ wa wc) 1.0)))    ; w_B = 1 - w_A - w_C > 0
(assert (<= u 1.0))                       ; |AB| <= r_c
(assert (<= v 1.0))                       ; |BC| <= r_c
(assert (<= (+ u v (* -2.0 t)) 1.0))      ; |AC| <= r_c
; |p - X|^2 for p = a A + c C is a^2 u + c^2 v + 2 a c t with (a, c) = (wa - [X=A], wc - [X=C])
(define-fun q ((a Real) (c Real)) Real (+ (* a a u) (* c c v) (* 2.0 a c t)))
(push 1) (assert (> (q (- wa 1.0) wc) 1.0)) (check-sat) (pop 1)
(push 1) (assert (> (q wa wc) 1.0)) (check-sat) (pop 1)
(push 1) (assert (> (q wa (- wc 1.0)) 1.0)) (check-sat) (pop 1)
