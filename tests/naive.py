"""A slow, plainly written reference of one SPR step (pure Python, no numba).

Written from the paper's text and the rules documented in replicate.dynamics,
not by calling the kernel: free Euler-Maruyama step, head rule (three sliding
realisations), tail rejection, body rule (a wall through the body: redrawn), length reflection.  Every wall check is
done in
full on every try.  Geometry here is also re-implemented plainly.
"""
from __future__ import annotations

import math

ON_WALL = 1e-12


class PlainChamber:
    def __init__(self, chamber):
        self.is_circle = chamber.kind == 1
        self.R = chamber.radius
        self.verts = [tuple(v) for v in chamber.vertices]

    def _segments(self):
        v = self.verts
        return [(v[i], v[(i + 1) % len(v)]) for i in range(len(v))]

    def nearest(self, px, py):
        if self.is_circle:
            r = math.hypot(px, py)
            return (self.R * px / r, self.R * py / r) if r > 0 else (self.R, 0.0)
        best = None
        for (ax, ay), (bx, by) in self._segments():
            dx, dy = bx - ax, by - ay
            t = ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)
            t = min(1.0, max(0.0, t))
            q = (ax + t * dx, ay + t * dy)
            d = math.hypot(px - q[0], py - q[1])
            if best is None or d < best[0]:
                best = (d, q)
        return best[1]

    def normal(self, hx, hy, qx, qy):
        """Outward normal at boundary point q (nearest the escaped head h)."""
        if self.is_circle:
            return qx / self.R, qy / self.R
        for (ax, ay), (bx, by) in self._segments():
            dx, dy = bx - ax, by - ay
            t = ((qx - ax) * dx + (qy - ay) * dy) / (dx * dx + dy * dy)
            on = math.hypot(qx - ax - t * dx, qy - ay - t * dy) < 1e-9
            if on and 1e-9 < t < 1 - 1e-9:  # inside a wall: its normal (outward for CCW vertices)
                L = math.hypot(dx, dy)
                return dy / L, -dx / L
        d = math.hypot(hx - qx, hy - qy)  # at a vertex
        return (hx - qx) / d, (hy - qy) / d

    def per_wall(self, h0, h, q):
        """The head's motion h - h0 projected onto the cone of the walls it would cross (corner_normal
        = per_wall): the wall nearest q and its two neighbours, those whose line h lies beyond.  Plain
        enumeration: at a reflex joint (a right turn) one wall's component only, the smaller positive;
        else every subset of the active walls' constraints, the nearest feasible motion."""
        segs = self._segments()
        n = len(segs)

        def unit_normal(k):
            (ax, ay), (bx, by) = segs[k]
            L = math.hypot(bx - ax, by - ay)
            return (by - ay) / L, -(bx - ax) / L, ((by - ay) * ax - (bx - ax) * ay) / L

        def seg_dist(k, px, py):
            (ax, ay), (bx, by) = segs[k]
            dx, dy = bx - ax, by - ay
            t = min(1.0, max(0.0, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)))
            return math.hypot(px - ax - t * dx, py - ay - t * dy)

        kb = min(range(n), key=lambda k: seg_dist(k, *q))
        d = (h[0] - h0[0], h[1] - h0[1])
        active = []
        for k in ((kb - 1) % n, kb, (kb + 1) % n):
            nx, ny, c = unit_normal(k)
            if nx * h[0] + ny * h[1] - c > ON_WALL and k not in [a for a, _ in active]:
                active.append((k, d[0] * nx + d[1] * ny))
        comp = dict(active)
        for j, k in (((kb - 1) % n, kb), (kb, (kb + 1) % n)):
            if j in comp and k in comp:
                (ax, ay), (bx, by) = segs[j]
                (cx, cy), (ex, ey) = segs[k]
                if (bx - ax) * (ey - cy) - (by - ay) * (ex - cx) < 0:  # reflex joint: the union, one wall
                    pos = [(comp[w], w) for w in (j, k) if comp[w] > 0]
                    if not pos:
                        return q
                    c, w = min(pos)
                    nx, ny, _ = unit_normal(w)
                    return h[0] - c * nx, h[1] - c * ny
        if not any(c > 0 for _, c in active):
            return q
        best = None
        for k, c in active:
            if c <= 0:
                continue
            nx, ny, _ = unit_normal(k)
            e = (d[0] - c * nx, d[1] - c * ny)
            if all(e[0] * unit_normal(j)[0] + e[1] * unit_normal(j)[1] <= 0 for j, _ in active if j != k) and (
                best is None or c < best[0]
            ):
                best = (c, nx, ny)
        if best is None:  # the cone's apex: the head keeps its place
            return h[0] - d[0], h[1] - d[1]
        c, nx, ny = best
        return h[0] - c * nx, h[1] - c * ny

    def body_crossed(self, t, h, tol=1e-9):
        """A wall properly crosses the segment t-h: each pair of ends strictly on either side of the other's line."""
        if self.is_circle:
            return False
        L = math.hypot(h[0] - t[0], h[1] - t[1])
        for (ax, ay), (bx, by) in self._segments():
            W = math.hypot(bx - ax, by - ay)
            side_t = ((bx - ax) * (t[1] - ay) - (by - ay) * (t[0] - ax)) / W  # > 0: left of the wall (inside, CCW)
            side_h = ((bx - ax) * (h[1] - ay) - (by - ay) * (h[0] - ax)) / W
            side_a = ((h[0] - t[0]) * (ay - t[1]) - (h[1] - t[1]) * (ax - t[0])) / L
            side_b = ((h[0] - t[0]) * (by - t[1]) - (h[1] - t[1]) * (bx - t[0])) / L
            if (
                min(side_t, side_h) < -tol
                and max(side_t, side_h) > tol
                and min(side_a, side_b) < -tol
                and max(side_a, side_b) > tol
            ):
                return True
        return False

    def inside(self, px, py):
        if self.is_circle:
            return math.hypot(px, py) - self.R <= ON_WALL
        crossings = 0
        for (x0, y0), (x1, y1) in self._segments():
            if (y0 > py) != (y1 > py):
                if px < x0 + (py - y0) * (x1 - x0) / (y1 - y0):
                    crossings += 1
        if crossings % 2 == 1:
            return True
        q = self.nearest(px, py)
        return math.hypot(px - q[0], py - q[1]) <= ON_WALL


def _head(x, y, th, l):
    return x + 0.5 * l * math.cos(th), y + 0.5 * l * math.sin(th)


def _tail(x, y, th, l):
    return x - 0.5 * l * math.cos(th), y - 0.5 * l * math.sin(th)


def _slide(x, y, th, l, cx, cy):
    """Head displacement -> translation along the axis + rotation about the centre (lever l/2)."""
    ex, ey = math.cos(th), math.sin(th)
    along = cx * ex + cy * ey
    perp = -cx * ey + cy * ex
    return x + along * ex, y + along * ey, th + perp / (l / 2)


def _aim(x, y, th, l, qx, qy):
    new = math.atan2(qy - y, qx - x)
    d = (new - th + math.pi) % (2 * math.pi) - math.pi
    th2 = th + d
    return qx - l / 2 * math.cos(th2), qy - l / 2 * math.sin(th2), th2


def naive_try(ch: PlainChamber, m, state, z):
    """One try: returns (new_state, status) with status 0 free, 1 head rule, -1 tail out, -2 a wall through the body."""
    x, y, th, l = state
    dt = m.dt
    lo, hi = m.bounds
    l1 = l
    if m.D_l > 0:
        l1 = l + math.sqrt(2 * m.D_l * dt) * z[3]
        if l1 > hi:
            l1 = 2 * hi - l1
        if l1 < lo:
            l1 = 2 * lo - l1
        if l1 > hi:
            l1 = hi
    Dt = m.D_t_value * ((l / m.l_r) ** 2 if m.dt_follows_length else 1.0)
    ex, ey = math.cos(th), math.sin(th)
    noise = math.sqrt(2 * Dt * dt)
    x1 = x + m.v_r * dt * ex + noise * (ex * z[0] - ey * z[1])
    y1 = y + m.v_r * dt * ey + noise * (ey * z[0] + ex * z[1])
    th1 = th + math.sqrt(2 * m.D_r * dt) * z[2]
    status = 0
    hx, hy = _head(x1, y1, th1, l1)
    if not ch.inside(hx, hy):
        status = 1
        qx, qy = ch.nearest(hx, hy)
        if getattr(m, "wall_rule", "excess") == "zero_normal":
            # the paper's literal words: remove the head's whole velocity component normal to the
            # boundary (a wall's outward normal; at a vertex the direction from it to the head, or
            # with corner_normal = per_wall every crossed wall's; on the circle the radial part)
            old_hx, old_hy = _head(x, y, th, l)
            if ch.is_circle:
                r, r0 = math.hypot(hx, hy), math.hypot(old_hx, old_hy)
                if r > r0:
                    qx, qy = hx * r0 / r, hy * r0 / r
            elif getattr(m, "corner_normal", "vertex") == "per_wall":
                qx, qy = ch.per_wall((old_hx, old_hy), (hx, hy), (qx, qy))
            else:
                nx, ny = ch.normal(hx, hy, qx, qy)
                dn = (hx - old_hx) * nx + (hy - old_hy) * ny
                if dn > 0:
                    qx, qy = hx - dn * nx, hy - dn * ny
        if m.sliding == "slide_excess":
            x1, y1, th1 = _slide(x1, y1, th1, l1, qx - hx, qy - hy)
        elif m.sliding == "slide_all":
            h0x, h0y = x + l1 / 2 * ex, y + l1 / 2 * ey
            x1, y1, th1 = _slide(x, y, th, l1, qx - h0x, qy - h0y)
        else:
            x1, y1, th1 = _aim(x1, y1, th1, l1, qx, qy)
        single = getattr(m, "head_rule_realisation", "exact") == "single_correction" and m.sliding != "project"
        if single:
            # the correction applied once; a head still beyond the wall: the rod translated onto it
            hx, hy = _head(x1, y1, th1, l1)
            if not ch.inside(hx, hy):
                qx, qy = ch.nearest(hx, hy)
                x1, y1 = x1 + qx - hx, y1 + qy - hy
        elif getattr(m, "wall_rule", "excess") == "zero_normal" and m.sliding != "project":
            # the literal rule: the head exactly at its target (the correction repeated, else placed)
            for it in range(9):
                hx, hy = _head(x1, y1, th1, l1)
                if (qx - hx) ** 2 + (qy - hy) ** 2 <= ON_WALL**2:
                    break
                if it < 8:
                    x1, y1, th1 = _slide(x1, y1, th1, l1, qx - hx, qy - hy)
                else:
                    x1, y1, th1 = _aim(x1, y1, th1, l1, qx, qy)
        for it in range(0 if single else 9):
            hx, hy = _head(x1, y1, th1, l1)
            if ch.inside(hx, hy):
                break
            qx, qy = ch.nearest(hx, hy)
            if it < 8:
                x1, y1, th1 = _slide(x1, y1, th1, l1, qx - hx, qy - hy)
            else:
                x1, y1, th1 = _aim(x1, y1, th1, l1, qx, qy)
    if not ch.inside(*_tail(x1, y1, th1, l1)):
        return (x, y, th, l), -1
    if getattr(m, "body_rule", "redraw") == "redraw" and ch.body_crossed(
        _tail(x1, y1, th1, l1), _head(x1, y1, th1, l1)
    ):
        return (x, y, th, l), -2  # a wall through the body: redrawn like the tail (body rule)
    return (x1, y1, th1, l1), status


def naive_run(ch: PlainChamber, m, state, noise, nsteps, restart_from=None):
    """Steps with redraws (rows of ``noise`` in order); returns the list of states after each step.

    With ``restart_from`` (a list of states), step i starts from ``restart_from[i]``
    instead of the reference's own previous state, so that a long run is compared
    step by step without the accumulation of round-off.
    """
    k = 0
    out = []
    for i in range(nsteps):
        if restart_from is not None:
            state = tuple(restart_from[i])
        tries = 0
        while True:
            new, status = naive_try(ch, m, state, noise[k])
            k += 1
            if status >= 0:
                break
            tries += 1
            if tries > m.max_retries:
                break
        if status >= 0:
            state = new
        out.append(state)
    return out, k
