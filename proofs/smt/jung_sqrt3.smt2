; Fig. 4.9 (claim 7): if three nodes A, B, C are pairwise within r_c = 1, every point P of their triangle
; is within r_c/sqrt(3) of one of them, so sensing disks of radius r_s >= r_c/sqrt(3) cover every Rips
; triangle. With P = l1 A + l2 B + l3 C (l >= 0, l1 + l2 + l3 = 1), three checked steps:
;   (1) l1 |PA|^2 + l2 |PB|^2 + l3 |PC|^2 = l1 l2 |AB|^2 + l1 l3 |AC|^2 + l2 l3 |BC|^2. Both sides are
;       the sum of an x part and a y part of the same form, and both are invariant under translation, so
;       it is the one-coordinate identity below with A at 0 (negated: unsat);
;   (2) x y d <= x y for x, y >= 0 and a squared side d in [0, 1], so the right-hand side is
;       <= l1 l2 + l1 l3 + l2 l3;
;   (3) l1 l2 + l1 l3 + l2 l3 <= 1/3 on the simplex.
; So the smallest |PX|^2, at most their l-weighted mean, is <= 1/3. Expected: unsat x 3.
; (1)
(declare-const l1 Real) (declare-const l2 Real) (declare-const b Real) (declare-const c Real)
(define-fun l3 () Real (- 1.0 l1 l2))
(define-fun p () Real (+ (* l2 b) (* l3 c)))
(assert (not (= (+ (* l1 p p) (* l2 (- p b) (- p b)) (* l3 (- p c) (- p c)))
                (+ (* l1 l2 b b) (* l1 l3 c c) (* l2 l3 (- b c) (- b c))))))
(check-sat)
(reset)
; (2)
(declare-const x Real) (declare-const y Real) (declare-const d Real)
(assert (and (>= x 0.0) (>= y 0.0) (>= d 0.0) (<= d 1.0)))
(assert (> (* x y d) (* x y)))
(check-sat)
(reset)
; (3)
(declare-const l1 Real) (declare-const l2 Real)
(define-fun l3 () Real (- 1.0 l1 l2))
(assert (and (>= l1 0.0) (>= l2 0.0) (>= l3 0.0)))
(assert (> (+ (* l1 l2) (* l1 l3) (* l2 l3)) (/ 1.0 3.0)))
(check-sat)
