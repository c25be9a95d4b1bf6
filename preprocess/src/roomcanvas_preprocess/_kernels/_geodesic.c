/*
 * Over 500 lines: the extension is one translation unit (preprocess/setup.py), whose queue,
 * visibility test and search share static inline helpers; the Python entry point is at its end.
 *
 * Anchor-propagating Dijkstra on a voxel grid: geodesic (shortest path through free voxels)
 * distances from one or more sources, any-angle.
 *
 * Every reached voxel stores an anchor: a point (the source, or a corner of a voxel cube the
 * path bends around) with the geodesic distance of that point ("base"). A voxel's distance is
 * base + |voxel - anchor|, so distances are exact straight lines wherever the anchor is visible.
 * A voxel takes the anchor of the face neighbour that reached it when the anchor is visible
 * from it. Visibility is interpolated, as in grid-based visibility: the ray towards the anchor
 * crosses the next layer of neighbours between four voxels, and the visibility is the bilinear
 * mix of theirs (a neighbour counts when it is finished and at least as close as the anchor
 * would make it); a blocked voxel on the ray hides the anchor. Below one half the anchor is
 * hidden and the voxel bends: it takes the best of the visible anchors of its finished
 * neighbours, a new anchor at a corner of its own cube (its distance from a finished neighbour's
 * anchor) and a new anchor at a finished neighbour's centre (a path through that neighbour).
 *
 * The queue is a ring of buckets 1/8 voxel wide (first in, first out within a bucket), which
 * keeps the wavefront's memory accesses coherent; distances come from anchors, so the order
 * within a bucket does not change them.
 *
 * Coordinates inside the kernel are voxel units; voxel (x, y, z) has its centre at (x, y, z)
 * and its cube spans +-0.5 around it. The grid is C-ordered with axes (z, y, x):
 * index = (z * ny + y) * nx + x.
 *
 * Memory: the caller provides dist (float32, the result); the kernel allocates 8 bytes per
 * voxel of work state, the bucket queue (the wavefront) and the table of anchors it creates,
 * with the raw Python allocator so that tracemalloc sees them. The GIL is released while it
 * runs.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdint.h>

#define ANCHOR_BITS 24
#define ANCHOR_BLOCKED ((1u << ANCHOR_BITS) - 1u)
#define MAX_ANCHORS (ANCHOR_BLOCKED - 1u)
#define N_BUCKETS 256
#define BUCKET_WIDTH 0.125 /* voxels */
#define EPS 1e-9
#define VISIBLE 0.5 /* an anchor is visible from a voxel at this interpolated visibility */

typedef struct {
    float x, y, z, base;
} anchor_t;

typedef struct {
    int32_t *items;
    Py_ssize_t head, size, cap; /* first-in first-out: items[head..size) are waiting */
} bucket_t;

/* per-voxel state, kept together so that one cache line serves all of a voxel's lookups */
typedef struct {
    float dist;   /* tentative, then final distance (voxel units); +inf until reached */
    uint32_t tag; /* anchor index (ANCHOR_BITS; ANCHOR_BLOCKED for blocked voxels) << 8, and
                   * the anchor's visibility in 1/255 once finished (accepted visibilities are
                   * at least 0.5, so 0 means "not finished") */
} voxel_t;

static inline uint32_t anchor_of(const voxel_t *v) { return v->tag >> 8; }
static inline int finished(const voxel_t *v) { return (v->tag & 0xFFu) != 0; }
static inline double visibility_of(const voxel_t *v) { return (v->tag & 0xFFu) * (1.0 / 255.0); }
static inline void set_anchor(voxel_t *v, uint32_t anchor) { v->tag = anchor << 8; }
static inline void finish(voxel_t *v, double vis) {
    uint32_t q = (uint32_t)(vis * 255.0 + 0.5);
    v->tag = (v->tag & ~0xFFu) | (q < 1u ? 1u : (q > 255u ? 255u : q));
}

typedef struct {
    voxel_t *vox;
    Py_ssize_t nx, ny, nz, nxy;
    bucket_t buckets[N_BUCKETS];
    int64_t current; /* absolute number of the bucket being emptied */
    Py_ssize_t queued;
    anchor_t *anchors;
    Py_ssize_t n_anchors, anchors_cap;
    int failed; /* allocation failure */
} grid_t;

/* ---- bucket queue: Dijkstra order up to BUCKET_WIDTH (an "untidy" priority queue) ----
 * Keys waiting in the queue lie within a few voxels above the current one (a finished voxel
 * offers its neighbours at most one voxel more, a bend at most two), so a ring of N_BUCKETS
 * buckets covers them. Within a bucket the order is arbitrary: distances come from anchors, not
 * from the order, and the voxels a visibility test reads are at least half a voxel closer.
 * Decrease-key pushes a duplicate; stale entries are skipped when popped. */

static int queue_push(grid_t *g, int32_t item) {
    int64_t b = (int64_t)(g->vox[item].dist * (1.0 / BUCKET_WIDTH));
    if (b < g->current) b = g->current;
    if (b >= g->current + N_BUCKETS) b = g->current + N_BUCKETS - 1;
    bucket_t *bk = &g->buckets[b % N_BUCKETS];
    if (bk->size == bk->cap) {
        Py_ssize_t cap = bk->cap ? 2 * bk->cap : 256;
        int32_t *items = PyMem_RawRealloc(bk->items, (size_t)cap * sizeof(int32_t));
        if (!items) {
            g->failed = 1;
            return -1;
        }
        bk->items = items;
        bk->cap = cap;
    }
    bk->items[bk->size++] = item;
    g->queued++;
    return 0;
}

/* The next voxel to finish, or -1 when the queue is empty. */
static int32_t queue_pop(grid_t *g) {
    while (g->queued > 0) {
        bucket_t *bk = &g->buckets[g->current % N_BUCKETS];
        if (bk->head == bk->size) {
            bk->head = bk->size = 0;
            g->current++;
            continue;
        }
        int32_t item = bk->items[bk->head++];
        g->queued--;
        if (finished(&g->vox[item])) continue;
        /* a voxel put back to +inf (a hidden seed) waits for a neighbour's offer */
        if (!(g->vox[item].dist < INFINITY)) continue;
        /* a key raised by a bend was queued again further on: this entry is stale */
        if ((int64_t)(g->vox[item].dist * (1.0 / BUCKET_WIDTH)) > g->current) continue;
        return item;
    }
    return -1;
}

static inline int queue_later(const grid_t *g, float key) {
    return (int64_t)(key * (1.0 / BUCKET_WIDTH)) > g->current;
}

static int32_t add_anchor(grid_t *g, double x, double y, double z, double base) {
    if (g->n_anchors >= (Py_ssize_t)MAX_ANCHORS) {
        g->failed = 2;
        return -1;
    }
    if (g->n_anchors == g->anchors_cap) {
        Py_ssize_t cap = g->anchors_cap ? 2 * g->anchors_cap : 1024;
        anchor_t *a = PyMem_RawRealloc(g->anchors, (size_t)cap * sizeof(anchor_t));
        if (!a) {
            g->failed = 1;
            return -1;
        }
        g->anchors = a;
        g->anchors_cap = cap;
    }
    anchor_t *a = &g->anchors[g->n_anchors];
    a->x = (float)x;
    a->y = (float)y;
    a->z = (float)z;
    a->base = (float)base;
    return (int32_t)g->n_anchors++;
}

static inline double via_anchor(const anchor_t *a, double x, double y, double z) {
    double dx = x - a->x, dy = y - a->y, dz = z - a->z;
    return a->base + sqrt(dx * dx + dy * dy + dz * dz);
}

static inline int in_grid(const grid_t *g, Py_ssize_t x, Py_ssize_t y, Py_ssize_t z) {
    return x >= 0 && y >= 0 && z >= 0 && x < g->nx && y < g->ny && z < g->nz;
}

static inline int is_free(const grid_t *g, Py_ssize_t x, Py_ssize_t y, Py_ssize_t z) {
    return in_grid(g, x, y, z) && anchor_of(&g->vox[z * g->nxy + y * g->nx + x]) != ANCHOR_BLOCKED;
}

/* Are all voxel cubes overlapping the box between voxel (x, y, z) and point a free? */
static int box_free(const grid_t *g, Py_ssize_t x, Py_ssize_t y, Py_ssize_t z,
                    const anchor_t *a) {
    double v[3] = {(double)x, (double)y, (double)z}, p[3] = {a->x, a->y, a->z};
    Py_ssize_t lo[3], hi[3];
    for (int i = 0; i < 3; i++) {
        double l = v[i] < p[i] ? v[i] : p[i], h = v[i] < p[i] ? p[i] : v[i];
        lo[i] = (Py_ssize_t)ceil(l - 0.5 + EPS);
        hi[i] = (Py_ssize_t)floor(h + 0.5 - EPS);
    }
    for (Py_ssize_t cz = lo[2]; cz <= hi[2]; cz++)
        for (Py_ssize_t cy = lo[1]; cy <= hi[1]; cy++)
            for (Py_ssize_t cx = lo[0]; cx <= hi[0]; cx++)
                if (!is_free(g, cx, cy, cz)) return 0;
    return 1;
}

/* Visibility of anchor a at the free voxel n = (nx_, ny_, nz_) for the interpolation: 1 when
 * a lies on n's own cube, else n's stored visibility when n is finished and at least as close
 * as a would make it. vis[] is negative for voxels not finished yet. */
static inline double neighbour_visibility(const grid_t *g, Py_ssize_t n, double nx_, double ny_,
                                          double nz_, const anchor_t *a, int near) {
    if (near) {
        double ex = a->x - nx_, ey = a->y - ny_, ez = a->z - nz_;
        if (fabs(ex) <= 0.5 + EPS && fabs(ey) <= 0.5 + EPS && fabs(ez) <= 0.5 + EPS) return 1.0;
    }
    const voxel_t *vn = &g->vox[n];
    if (!finished(vn)) return 0.0;
    if (g->anchors + anchor_of(vn) != a) {
        double ex = a->x - nx_, ey = a->y - ny_, ez = a->z - nz_;
        double expected = a->base + sqrt(ex * ex + ey * ey + ez * ez);
        if ((double)vn->dist > expected + 1e-4 + 1e-6 * expected) return 0.0;
    }
    return visibility_of(vn);
}

static inline int floor_unit(double q) { return q >= 1.0 ? 1 : (q < 0.0 ? -1 : 0); } /* q in [-1, 1] */

/* Visibility (0..1) of anchor a from voxel (x, y, z). The ray towards a leaves the voxel's
 * cube through the face on the dominant axis and reaches the middle of the next layer of
 * neighbours at q = dir / max|dir|. The visibility there is interpolated bilinearly from the
 * (up to) four neighbours around q (grid-based visibility); a blocked neighbour that the ray
 * actually crosses on its way to q hides the anchor outright. */
static double anchor_visibility(const grid_t *g, Py_ssize_t x, Py_ssize_t y, Py_ssize_t z,
                                const anchor_t *a) {
    double d[3] = {a->x - (double)x, a->y - (double)y, a->z - (double)z};
    int ax = 0;
    if (fabs(d[1]) > fabs(d[ax])) ax = 1;
    if (fabs(d[2]) > fabs(d[ax])) ax = 2;
    double m = fabs(d[ax]);
    if (m <= 1.0 + EPS) return box_free(g, x, y, z, a) ? 1.0 : 0.0;
    int near = m <= 1.5 + EPS;
    int b = ax == 0 ? 1 : 0, e = ax == 2 ? 1 : 2;
    double inv = 1.0 / m;
    double qb = d[b] * inv, qe = d[e] * inv;
    int ob0 = floor_unit(qb), oe0 = floor_unit(qe);
    double wb = qb - ob0, we = qe - oe0;
    /* offsets along b / e of the cubes the ray crosses: 0, and the sign when it passes +-0.5 */
    int cross_b = qb > 0.5 ? 1 : (qb < -0.5 ? -1 : 0);
    int cross_e = qe > 0.5 ? 1 : (qe < -0.5 ? -1 : 0);
    Py_ssize_t v[3] = {x, y, z};
    Py_ssize_t dims[3] = {g->nx, g->ny, g->nz};
    Py_ssize_t stride[3] = {1, g->nx, g->nxy};
    Py_ssize_t layer = v[ax] + (d[ax] > 0 ? 1 : -1);
    if (layer < 0 || layer >= dims[ax]) return 0.0;
    Py_ssize_t base_index = v[2] * g->nxy + v[1] * g->nx + v[0] + (layer - v[ax]) * stride[ax];
    double coords[3];
    coords[ax] = (double)layer;
    double vis = 0.0;
    for (int ib = 0; ib < 2; ib++) {
        double wgt_b = ib ? wb : 1.0 - wb;
        int ob = ob0 + ib;
        int crossed_b = ob == 0 || ob == cross_b;
        Py_ssize_t cb = v[b] + ob;
        if (cb < 0 || cb >= dims[b]) {
            if (crossed_b && wgt_b > 0.0) return 0.0;
            continue;
        }
        coords[b] = (double)cb;
        for (int ie = 0; ie < 2; ie++) {
            double wgt = wgt_b * (ie ? we : 1.0 - we);
            int oe = oe0 + ie;
            int crossed = crossed_b && (oe == 0 || oe == cross_e);
            if (wgt <= 0.0 && !crossed) continue;
            Py_ssize_t ce = v[e] + oe;
            if (ce < 0 || ce >= dims[e]) {
                if (crossed) return 0.0;
                continue;
            }
            Py_ssize_t n = base_index + ob * stride[b] + oe * stride[e];
            if (anchor_of(&g->vox[n]) == ANCHOR_BLOCKED) {
                if (crossed) return 0.0;
                continue;
            }
            if (wgt > 0.0) {
                coords[e] = (double)ce;
                vis += wgt * neighbour_visibility(g, n, coords[0], coords[1], coords[2], a, near);
            }
        }
    }
    return vis;
}

/* Is the free neighbour (x + ox, y + oy, z + oz) joined to voxel (x, y, z) through free voxels
 * of the 2 x 2 x 2 block they span (not only along an edge or at a corner between blocked
 * voxels)? */
static int touching(const grid_t *g, Py_ssize_t x, Py_ssize_t y, Py_ssize_t z, int ox, int oy,
                    int oz) {
    int steps[3][3] = {{ox, 0, 0}, {0, oy, 0}, {0, 0, oz}};
    int axes[3], n = 0;
    for (int i = 0; i < 3; i++)
        if (steps[i][i]) axes[n++] = i;
    if (n <= 1) return 1;
    if (n == 2) {
        const int *a = steps[axes[0]], *b = steps[axes[1]];
        return is_free(g, x + a[0], y + a[1], z + a[2]) || is_free(g, x + b[0], y + b[1], z + b[2]);
    }
    static const int orders[6][2] = {{0, 1}, {0, 2}, {1, 0}, {1, 2}, {2, 0}, {2, 1}};
    for (int o = 0; o < 6; o++) {
        const int *a = steps[orders[o][0]], *b = steps[orders[o][1]];
        if (is_free(g, x + a[0], y + a[1], z + a[2]) &&
            is_free(g, x + a[0] + b[0], y + a[1] + b[1], z + a[2] + b[2]))
            return 1;
    }
    return 0;
}

/* The anchor failed for voxel v: the best of the finished neighbours' visible anchors, a corner
 * of v's cube and a finished neighbour's centre. Returns the distance and sets *best_anchor
 * (-1 when no neighbour is finished) and *best_vis. */
static double bend(grid_t *g, Py_ssize_t x, Py_ssize_t y, Py_ssize_t z, int32_t failed_anchor,
                   int32_t *best_anchor, double *best_vis) {
    double best = INFINITY;
    int32_t best_id = -1;
    *best_vis = 1.0;
    /* corner candidates: corner (cx, cy, cz) in {-1, +1}^3 halves around the voxel */
    double corner_base[8];
    for (int c = 0; c < 8; c++) corner_base[c] = INFINITY;

    for (int oz = -1; oz <= 1; oz++) {
        for (int oy = -1; oy <= 1; oy++) {
            for (int ox = -1; ox <= 1; ox++) {
                if (!ox && !oy && !oz) continue;
                Py_ssize_t nx_ = x + ox, ny_ = y + oy, nz_ = z + oz;
                if (!is_free(g, nx_, ny_, nz_)) continue;
                Py_ssize_t n = nz_ * g->nxy + ny_ * g->nx + nx_;
                if (!finished(&g->vox[n])) continue;
                int32_t an = (int32_t)anchor_of(&g->vox[n]);
                const anchor_t *a = &g->anchors[an];
                if (an != failed_anchor) {
                    double d = via_anchor(a, (double)x, (double)y, (double)z);
                    if (d < best) {
                        double vis = anchor_visibility(g, x, y, z, a);
                        if (vis >= VISIBLE) {
                            best = d;
                            best_id = an;
                            *best_vis = vis;
                        }
                    }
                }
                /* corners of v's cube that also belong to n's cube, unless n touches v only
                 * along an edge or at a corner between blocked voxels */
                if (!touching(g, x, y, z, ox, oy, oz)) continue;
                for (int c = 0; c < 8; c++) {
                    int cx = (c & 1) ? 1 : -1, cy = (c & 2) ? 1 : -1, cz = (c & 4) ? 1 : -1;
                    if ((ox && ox != cx) || (oy && oy != cy) || (oz && oz != cz)) continue;
                    double b = via_anchor(a, x + 0.5 * cx, y + 0.5 * cy, z + 0.5 * cz);
                    if (b < corner_base[c]) corner_base[c] = b;
                }
            }
        }
    }
    int best_corner = -1;
    for (int c = 0; c < 8; c++) {
        if (corner_base[c] == INFINITY) continue;
        double d = corner_base[c] + 0.8660254037844386; /* |centre - corner| */
        if (d < best) {
            best = d;
            best_corner = c;
            *best_vis = 1.0;
        }
    }
    /* the path through a finished neighbour's centre is always there: it keeps the distance
     * within one step of the neighbours' however the anchors fail */
    Py_ssize_t best_n = -1;
    for (int oz = -1; oz <= 1; oz++)
        for (int oy = -1; oy <= 1; oy++)
            for (int ox = -1; ox <= 1; ox++) {
                if (!ox && !oy && !oz) continue;
                if (!is_free(g, x + ox, y + oy, z + oz)) continue;
                Py_ssize_t n = (z + oz) * g->nxy + (y + oy) * g->nx + x + ox;
                if (!finished(&g->vox[n])) continue;
                double d = g->vox[n].dist + sqrt((double)(ox * ox + oy * oy + oz * oz));
                if (d >= best) continue;
                if (!touching(g, x, y, z, ox, oy, oz)) continue;
                best = d;
                best_n = n;
            }
    if (best_n >= 0) {
        Py_ssize_t nx_ = best_n % g->nx, ny_ = (best_n / g->nx) % g->ny, nz_ = best_n / g->nxy;
        best_id = add_anchor(g, (double)nx_, (double)ny_, (double)nz_, g->vox[best_n].dist);
        *best_vis = 1.0;
    } else if (best_corner >= 0) {
        int c = best_corner;
        double cx = x + ((c & 1) ? 0.5 : -0.5), cy = y + ((c & 2) ? 0.5 : -0.5);
        double cz = z + ((c & 4) ? 0.5 : -0.5);
        best_id = add_anchor(g, cx, cy, cz, corner_base[c]);
    }
    *best_anchor = best_id;
    return best;
}

static void run(grid_t *g) {
    static const int off[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    while (!g->failed) {
        int32_t v = queue_pop(g);
        if (v < 0) break;
        Py_ssize_t x = v % g->nx, y = (v / g->nx) % g->ny, z = v / g->nxy;
        int32_t av = (int32_t)anchor_of(&g->vox[v]);
        double vis = anchor_visibility(g, x, y, z, &g->anchors[av]);
        if (vis < VISIBLE) {
            int32_t na = -1;
            double d = bend(g, x, y, z, av, &na, &vis);
            if (g->failed) break;
            if (na < 0) {
                /* nothing finished around v sees anything (a seed hidden from the source):
                 * wait for a neighbour to reach it */
                g->vox[v].dist = INFINITY;
                continue;
            }
            set_anchor(&g->vox[v], (uint32_t)na);
            g->vox[v].dist = (float)d;
            if (queue_later(g, g->vox[v].dist)) {
                queue_push(g, v);
                continue;
            }
            av = na;
        }
        finish(&g->vox[v], vis);
        const anchor_t *a = &g->anchors[av];
        int interior = x > 0 && y > 0 && z > 0 && x < g->nx - 1 && y < g->ny - 1 && z < g->nz - 1;
        for (int k = 0; k < 6; k++) {
            Py_ssize_t ux = x + off[k][0], uy = y + off[k][1], uz = z + off[k][2];
            Py_ssize_t u = v + off[k][0] + off[k][1] * g->nx + off[k][2] * g->nxy;
            if (!interior && !in_grid(g, ux, uy, uz)) continue;
            voxel_t *vu = &g->vox[u];
            if (anchor_of(vu) == ANCHOR_BLOCKED || finished(vu)) continue;
            double d = via_anchor(a, (double)ux, (double)uy, (double)uz);
            if ((float)d < vu->dist) {
                vu->dist = (float)d;
                set_anchor(vu, (uint32_t)av);
                queue_push(g, (int32_t)u);
            }
        }
    }
}

static int get_buffer(PyObject *obj, Py_buffer *view, int writable, Py_ssize_t itemsize,
                      Py_ssize_t count, const char *name) {
    int flags = PyBUF_C_CONTIGUOUS | (writable ? PyBUF_WRITABLE : 0);
    if (PyObject_GetBuffer(obj, view, flags) < 0) return -1;
    if (view->len != itemsize * count) {
        PyErr_Format(PyExc_ValueError, "%s: expected %zd bytes, got %zd", name, itemsize * count,
                     view->len);
        PyBuffer_Release(view);
        return -1;
    }
    return 0;
}

PyDoc_STRVAR(geodesic_doc,
             "geodesic(blocked, nz, ny, nx, seeds, seed_anchor, anchors, dist)\n"
             "\n"
             "Fill dist (float32[n], voxel units; the caller fills it with +inf, which stays\n"
             "where nothing is reached) from seeded voxels. blocked: uint8[n], n = nz * ny * nx;\n"
             "seeds: int64[k] voxel indices; seed_anchor: int32[k] indices into anchors:\n"
             "float64[m * 4] rows (x, y, z, base) in voxel units. Returns the number of anchors\n"
             "in the final table (the given ones and the bend corners created).");

static PyObject *geodesic(PyObject *self, PyObject *args) {
    PyObject *o_blocked, *o_seeds, *o_seed_anchor, *o_anchors, *o_dist;
    Py_ssize_t nz, ny, nx;
    if (!PyArg_ParseTuple(args, "OnnnOOOO", &o_blocked, &nz, &ny, &nx, &o_seeds, &o_seed_anchor,
                          &o_anchors, &o_dist))
        return NULL;
    if (nz <= 0 || ny <= 0 || nx <= 0 || nz * ny * nx >= INT32_MAX) {
        PyErr_SetString(PyExc_ValueError, "grid must be non-empty and hold fewer than 2**31 voxels");
        return NULL;
    }
    Py_ssize_t n = nz * ny * nx;
    Py_buffer b_blocked, b_seeds, b_seed_anchor, b_anchors, b_dist;
    if (get_buffer(o_blocked, &b_blocked, 0, 1, n, "blocked") < 0) return NULL;
    if (PyObject_GetBuffer(o_seeds, &b_seeds, PyBUF_C_CONTIGUOUS) < 0) goto fail0;
    Py_ssize_t k = b_seeds.len / 8;
    if (get_buffer(o_seed_anchor, &b_seed_anchor, 0, 4, k, "seed_anchor") < 0) goto fail1;
    if (PyObject_GetBuffer(o_anchors, &b_anchors, PyBUF_C_CONTIGUOUS) < 0) goto fail2;
    Py_ssize_t m = b_anchors.len / 32;
    if (get_buffer(o_dist, &b_dist, 1, 4, n, "dist") < 0) goto fail3;

    static const grid_t empty = {0};
    grid_t g = empty;
    const uint8_t *blocked = b_blocked.buf;
    float *out = b_dist.buf;
    g.nx = nx;
    g.ny = ny;
    g.nz = nz;
    g.nxy = nx * ny;
    const int64_t *seeds = b_seeds.buf;
    const int32_t *seed_anchor = b_seed_anchor.buf;
    const double *anchors = b_anchors.buf;
    int bad_input = 0;
    Py_ssize_t result = 0;

    Py_BEGIN_ALLOW_THREADS;
    g.vox = PyMem_RawMalloc((size_t)n * sizeof(voxel_t));
    if (!g.vox) g.failed = 1;
    for (Py_ssize_t i = 0; i < n && !g.failed; i++) {
        g.vox[i].dist = out[i];
        set_anchor(&g.vox[i], blocked[i] ? ANCHOR_BLOCKED : 0u);
    }
    for (Py_ssize_t i = 0; i < m && !g.failed; i++)
        add_anchor(&g, anchors[4 * i], anchors[4 * i + 1], anchors[4 * i + 2], anchors[4 * i + 3]);
    for (Py_ssize_t i = 0; i < k && !g.failed; i++) {
        int64_t s = seeds[i];
        int32_t a = seed_anchor[i];
        if (s < 0 || s >= n || a < 0 || a >= m || blocked[s] || m > (Py_ssize_t)MAX_ANCHORS) {
            bad_input = 1;
            break;
        }
        Py_ssize_t x = s % nx, y = (s / nx) % ny, z = s / (nx * ny);
        double d = via_anchor(&g.anchors[a], (double)x, (double)y, (double)z);
        if ((float)d < g.vox[s].dist) {
            g.vox[s].dist = (float)d;
            set_anchor(&g.vox[s], (uint32_t)a);
            queue_push(&g, (int32_t)s);
        }
    }
    if (!bad_input && !g.failed) {
        run(&g);
        for (Py_ssize_t i = 0; i < n; i++) out[i] = g.vox[i].dist;
    }
    result = g.n_anchors;
    if (g.vox) PyMem_RawFree(g.vox);
    for (int i = 0; i < N_BUCKETS; i++) PyMem_RawFree(g.buckets[i].items);
    PyMem_RawFree(g.anchors);
    Py_END_ALLOW_THREADS;

    PyBuffer_Release(&b_dist);
    PyBuffer_Release(&b_anchors);
    PyBuffer_Release(&b_seed_anchor);
    PyBuffer_Release(&b_seeds);
    PyBuffer_Release(&b_blocked);
    if (g.failed == 2) {
        PyErr_SetString(PyExc_RuntimeError, "too many bend anchors for the kernel's 24-bit index");
        return NULL;
    }
    if (g.failed) return PyErr_NoMemory();
    if (bad_input) {
        PyErr_SetString(PyExc_ValueError, "seed outside the grid, on a blocked voxel, or bad anchor");
        return NULL;
    }
    return PyLong_FromSsize_t(result);

fail3:
    PyBuffer_Release(&b_anchors);
fail2:
    PyBuffer_Release(&b_seed_anchor);
fail1:
    PyBuffer_Release(&b_seeds);
fail0:
    PyBuffer_Release(&b_blocked);
    return NULL;
}

static PyMethodDef methods[] = {
    {"geodesic", geodesic, METH_VARARGS, geodesic_doc},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "_geodesic", "Compiled kernel for geodesic distance fields.", -1, methods,
};

PyMODINIT_FUNC PyInit__geodesic(void) { return PyModule_Create(&module); }
