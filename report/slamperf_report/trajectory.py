"""Trajectory error over time, for plots (the headline numbers come from summary.json).

The estimate is associated with the ground truth like evo (nearest stamp within t_max_diff)
and aligned with the matrix `slamperf run` stored in summary.json (ate.alignment.matrix);
without one, an SE(3) Umeyama fit is computed here (Umeyama 1991, eqs. 34–43).
"""

from __future__ import annotations

from typing import Optional, Tuple

import numpy as np

from .loader import Trajectory


def associate(est: Trajectory, gt: Trajectory, t_max_diff: float = 0.01):
    """Indices (i_est, i_gt) of matched poses, nearest GT stamp within t_max_diff."""
    if not est.t or not gt.t:
        return np.array([], int), np.array([], int)
    te, tg = np.asarray(est.t), np.asarray(gt.t)
    order = np.argsort(tg)
    tg_sorted = tg[order]
    pos = np.clip(np.searchsorted(tg_sorted, te), 1, len(tg_sorted) - 1) if len(tg) > 1 else np.zeros(len(te), int)
    if len(tg) > 1:
        left, right = tg_sorted[pos - 1], tg_sorted[pos]
        pick = np.where(np.abs(te - left) <= np.abs(te - right), pos - 1, pos)
    else:
        pick = pos
    ok = np.abs(tg_sorted[pick] - te) <= t_max_diff
    return np.nonzero(ok)[0], order[pick[ok]]


def umeyama_se3(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """4x4 T minimising |y - T x|^2 for 3xN point sets (no scale)."""
    mx, my = x.mean(axis=1, keepdims=True), y.mean(axis=1, keepdims=True)
    cov = (y - my) @ (x - mx).T / x.shape[1]
    u, _, vt = np.linalg.svd(cov)
    s = np.eye(3)
    if np.linalg.det(u) * np.linalg.det(vt) < 0:
        s[2, 2] = -1
    r = u @ s @ vt
    t = my - r @ mx
    out = np.eye(4)
    out[:3, :3], out[:3, 3] = r, t[:, 0]
    return out


def aligned_errors(est: Trajectory, gt: Trajectory, alignment: Optional[list] = None,
                   t_max_diff: float = 0.01) -> Optional[Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]]:
    """(t, error_m, aligned_xyz, gt_xyz) for matched poses, or None without overlap."""
    ie, ig = associate(est, gt, t_max_diff)
    if len(ie) < 3:
        return None
    pe = np.asarray(est.xyz)[ie].T
    pg = np.asarray(gt.xyz)[ig].T
    if alignment is not None and len(alignment) == 16:
        T = np.asarray(alignment, float).reshape(4, 4)
    else:
        T = umeyama_se3(pe, pg)
    pa = T[:3, :3] @ pe + T[:3, 3:4]
    err = np.linalg.norm(pa - pg, axis=0)
    return np.asarray(est.t)[ie], err, pa, pg
