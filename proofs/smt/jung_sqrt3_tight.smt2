; The bound of jung_sqrt3.smt2 is tight (claim 7): the centroid of the equilateral triangle of side
; r_c = 1 is at distance exactly 1/sqrt(3) from all three vertices, so any r_s < r_c/sqrt(3) leaves it
; uncovered. Expected: unsat (it is not true that some vertex is nearer than 1/sqrt(3)).
(set-logic QF_NRA)
(declare-const h Real)                         ; the height sqrt(3)/2
(assert (and (> h 0.0) (= (* h h) 0.75)))
(define-fun sq ((x Real) (y Real)) Real (+ (* x x) (* y y)))
; A = (0,0), B = (1,0), C = (1/2, h), sides exactly 1; G = (1/2, h/3)
(assert (or (< (sq 0.5 (/ h 3.0)) (/ 1.0 3.0))
            (< (sq -0.5 (/ h 3.0)) (/ 1.0 3.0))
            (< (sq 0.0 (- (/ h 3.0) h)) (/ 1.0 3.0))))
(check-sat)
