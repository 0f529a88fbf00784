; Lemma 4.1 for m = 2 and equal amplitudes (claim 2): every critical point of
; U(p) = |p-A|^2 + |p-B|^2 + |p-C|^2 lies within r_c of A, B and C when |AB| <= r_c and |BC| <= r_c
; (A-C unconstrained). U is convex, so its local minima are its critical points; grad U = 0 gives
; p = (A + B + C)/3. Units r_c = 1, B at the origin.
; Gram form (exact in the plane): u = |A|^2, v = |C|^2, t = A.C with u, v >= 0 and t^2 <= u v. Then
;   |p - A|^2 = (4u - 4t + v)/9,  |p - B|^2 = (u + 2t + v)/9,  |p - C|^2 = (u - 4t + 4v)/9.
; One negated case per actuator. Expected: unsat x 3.
(set-logic QF_NRA)
(declare-const u Real) (declare-const v Real) (declare-const t Real)
(assert (and (>= u 0.0) (>= v 0.0) (<= (* t t) (* u v))))
(assert (<= u 1.0))   ; |AB| <= r_c
(assert (<= v 1.0))   ; |BC| <= r_c
(push 1) (assert (> (/ (+ (* 4.0 u) (* -4.0 t) v) 9.0) 1.0)) (check-sat) (pop 1)   ; out of A's range
(push 1) (assert (> (/ (+ u (* 2.0 t) v) 9.0) 1.0)) (check-sat) (pop 1)            ; out of B's range
(push 1) (assert (> (/ (+ u (* -4.0 t) (* 4.0 v)) 9.0) 1.0)) (check-sat) (pop 1)   ; out of C's range
