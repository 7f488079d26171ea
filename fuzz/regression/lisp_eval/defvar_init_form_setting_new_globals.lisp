(defvar *fz-dv-a* (dotimes (i 3000) (set (intern (format nil "FZ-DV-~A" i)) i)))
(defparameter *fz-dp-a* (dotimes (i 3000) (set (intern (format nil "FZ-DP-~A" i)) i)))
