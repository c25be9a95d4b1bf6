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
 * The search runs on a box: the bounding box of the free voxels with a frame of one blocked
 * voxel around it, so that no neighbour lookup needs a bounds check (every voxel it looks at
 * is within one voxel of a free one). A finished voxel offers its anchor to its six face
 * neighbours; a neighbour already offered the same anchor would get the same distance and is
 * skipped without computing it. Where the time goes: about a third in the visibility test, the
 * rest mostly in the offers, that is in reading the neighbours' state a row or a layer away
 * (the queue prefetches it for the items a few places ahead); bends are 2 % of the voxels in
 * the benchmark's two rooms, 10 % on a floor of many small rooms.
 *
 * Coordinates inside the kernel are voxel units of the box; voxel (x, y, z) has its centre at
 * (x, y, z) and its cube spans +-0.5 around it. Grid and box are C-ordered with axes
 * (z, y, x): index = (z * ny + y) * nx + x. Queue items are box coordinates packed in 64 bits.
 *
 * Memory: the caller provides dist (float32, the result); the kernel allocates 8 bytes per
 * voxel of the box of work state, the bucket queue (the wavefront) and the table of anchors
 * it creates, with the raw Python allocator so that tracemalloc sees them. The GIL is released
 * while it runs (the buffers are obtained before).
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#define ANCHOR_BITS 24
#define ANCHOR_BLOCKED ((1u << ANCHOR_BITS) - 1u)
#define MAX_ANCHORS (ANCHOR_BLOCKED - 1u)
#define N_BUCKETS 256
#define BUCKET_WIDTH 0.125 /* voxels */
#define EPS 1e-9
#define PREFETCH_AHEAD 6 /* queue items ahead whose state is fetched early */
#define VISIBLE 0.5 /* an anchor is visible from a voxel at this interpolated visibility */

typedef struct {
    float x, y, z, base;
} anchor_t;

/* queue items: a voxel's box coordinates, x | y << 21 | z << 42 */
typedef uint64_t item_t;
#define PACK(x, y, z) ((item_t)(x) | ((item_t)(y) << 21) | ((item_t)(z) << 42))
#define MASK21 ((item_t)0x1FFFFF)
#define MAX_SIDE ((Py_ssize_t)0x1FFFFF - 2) /* a side of the grid; the box adds a frame */

typedef struct {
    item_t *items;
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
    Py_ssize_t nx, ny, nz, nxy; /* the box the kernel works on: the free voxels' box and a
                                 * frame of blocked voxels around it */
    bucket_t buckets[N_BUCKETS];
    int64_t current; /* absolute number of the bucket being emptied */
    Py_ssize_t queued;
    anchor_t *anchors;
    Py_ssize_t n_anchors, anchors_cap;
    int failed; /* allocation failure */
} grid_t;

static inline Py_ssize_t at(const grid_t *g, Py_ssize_t x, Py_ssize_t y, Py_ssize_t z) {
    return z * g->nxy + y * g->nx + x;
}

/* ---- bucket queue: Dijkstra order up to BUCKET_WIDTH (an "untidy" priority queue) ----
 * Keys waiting in the queue lie within a few voxels above the current one (a finished voxel
 * offers its neighbours at most one voxel more, a bend at most two), so a ring of N_BUCKETS
 * buckets covers them. Within a bucket the order is arbitrary: distances come from anchors, not
 * from the order, and the voxels a visibility test reads are at least half a voxel closer.
 * Decrease-key pushes a duplicate; stale entries are skipped when popped. */

static int bucket_grow(grid_t *g, bucket_t *bk) {
    Py_ssize_t cap = bk->cap ? 2 * bk->cap : 256;
    item_t *items = PyMem_RawRealloc(bk->items, (size_t)cap * sizeof(item_t));
    if (!items) {
        g->failed = 1;
        return -1;
    }
    bk->items = items;
    bk->cap = cap;
    return 0;
}

static inline void queue_push(grid_t *g, item_t item, float key) {
    int64_t b = (int64_t)(key * (1.0 / BUCKET_WIDTH));
    if (b < g->current) b = g->current;
    if (b >= g->current + N_BUCKETS) b = g->current + N_BUCKETS - 1;
    bucket_t *bk = &g->buckets[b & (N_BUCKETS - 1)];
    if (bk->size == bk->cap && bucket_grow(g, bk) < 0) return;
    bk->items[bk->size++] = item;
    g->queued++;
}

/* The next voxel to finish (*vox is its state), or 0 when the queue is empty (no voxel of the
 * frame is ever queued). */
static item_t queue_pop(grid_t *g, voxel_t **vox) {
    while (g->queued > 0) {
        bucket_t *bk = &g->buckets[g->current & (N_BUCKETS - 1)];
        if (bk->head == bk->size) {
            bk->head = bk->size = 0;
            g->current++;
            continue;
        }
        item_t item = bk->items[bk->head++];
        g->queued--;
#if defined(__GNUC__) || defined(__clang__)
        /* the wavefront jumps between rows and layers: fetch the state of a voxel a few
         * places further on in the bucket, and of its neighbours there, ahead of time */
        if (bk->head + PREFETCH_AHEAD < bk->size) {
            item_t ahead = bk->items[bk->head + PREFETCH_AHEAD];
            const voxel_t *p = &g->vox[at(g, ahead & MASK21, (ahead >> 21) & MASK21, ahead >> 42)];
            __builtin_prefetch(p);
            __builtin_prefetch(p + g->nx);
            __builtin_prefetch(p - g->nx);
            __builtin_prefetch(p + g->nxy);
            __builtin_prefetch(p - g->nxy);
        }
#endif
        voxel_t *v = &g->vox[at(g, item & MASK21, (item >> 21) & MASK21, item >> 42)];
        if (finished(v)) continue;
        /* a voxel put back to +inf (a hidden seed) waits for a neighbour's offer */
        if (!(v->dist < INFINITY)) continue;
        /* a key raised by a bend was queued again further on: this entry is stale */
        if ((int64_t)(v->dist * (1.0 / BUCKET_WIDTH)) > g->current) continue;
        *vox = v;
        return item;
    }
    return 0;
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

/* Only ever asked within one voxel of a free voxel: the blocked frame keeps that in the box. */
static inline int is_free(const grid_t *g, Py_ssize_t x, Py_ssize_t y, Py_ssize_t z) {
    return anchor_of(&g->vox[at(g, x, y, z)]) != ANCHOR_BLOCKED;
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

/* Visibility of anchor a at the free voxel vn for the interpolation, with (ea, eb, ee) the
 * offset from vn's centre to a: 1 when a lies on vn's own cube, else vn's stored visibility
 * when vn is finished and at least as close as a would make it. */
static inline double neighbour_visibility(const voxel_t *vn, const anchor_t *anchors, double ea,
                                          double eb, double ee, const anchor_t *a, int near) {
    if (near && fabs(ea) <= 0.5 + EPS && fabs(eb) <= 0.5 + EPS && fabs(ee) <= 0.5 + EPS)
        return 1.0;
    if (!finished(vn)) return 0.0;
    if (anchors + anchor_of(vn) != a) {
        double expected = a->base + sqrt(ea * ea + eb * eb + ee * ee);
        if ((double)vn->dist > expected + 1e-4 + 1e-6 * expected) return 0.0;
    }
    return visibility_of(vn);
}

static inline int floor_unit(double q) { return q >= 1.0 ? 1 : (q < 0.0 ? -1 : 0); } /* q in [-1, 1] */

/* Visibility (0..1) of anchor a from voxel (x, y, z). The ray towards a leaves the voxel's
 * cube through the face on the dominant axis and reaches the middle of the next layer of
 * neighbours at q = dir / max|dir|. The visibility there is interpolated bilinearly from the
 * (up to) four neighbours around q (grid-based visibility); a blocked neighbour that the ray
 * actually crosses on its way to q hides the anchor outright. The work is done in the frame
 * of the dominant axis (a) and the two others (b, e), with the strides of the three. */
static double anchor_visibility(const grid_t *g, Py_ssize_t x, Py_ssize_t y, Py_ssize_t z,
                                const anchor_t *a) {
    double dx = a->x - (double)x, dy = a->y - (double)y, dz = a->z - (double)z;
    double da, db, de;
    Py_ssize_t sa, sb, se;
    if (fabs(dy) > fabs(dx)) {
        if (fabs(dz) > fabs(dy)) {
            da = dz, db = dx, de = dy, sa = g->nxy, sb = 1, se = g->nx;
        } else {
            da = dy, db = dx, de = dz, sa = g->nx, sb = 1, se = g->nxy;
        }
    } else if (fabs(dz) > fabs(dx)) {
        da = dz, db = dx, de = dy, sa = g->nxy, sb = 1, se = g->nx;
    } else {
        da = dx, db = dy, de = dz, sa = 1, sb = g->nx, se = g->nxy;
    }
    double m = fabs(da);
    if (m <= 1.0 + EPS) return box_free(g, x, y, z, a) ? 1.0 : 0.0;
    int near = m <= 1.5 + EPS;
    double inv = 1.0 / m;
    double qb = db * inv, qe = de * inv;
    int ob0 = floor_unit(qb), oe0 = floor_unit(qe);
    double wb = qb - ob0, we = qe - oe0;
    /* offsets along b / e of the cubes the ray crosses: 0, and the sign when it passes +-0.5 */
    int cross_b = qb > 0.5 ? 1 : (qb < -0.5 ? -1 : 0);
    int cross_e = qe > 0.5 ? 1 : (qe < -0.5 ? -1 : 0);
    /* v is free, so the layer and the cells around q lie in the box (its frame is blocked) */
    const voxel_t *layer = &g->vox[at(g, x, y, z) + (da > 0 ? sa : -sa)];
    double ea = m - 1.0; /* |offset along a| from the layer to the anchor */
    double vis = 0.0;
    for (int ib = 0; ib < 2; ib++) {
        double wgt_b = ib ? wb : 1.0 - wb;
        int ob = ob0 + ib;
        int crossed_b = ob == 0 || ob == cross_b;
        for (int ie = 0; ie < 2; ie++) {
            double wgt = wgt_b * (ie ? we : 1.0 - we);
            int oe = oe0 + ie;
            int crossed = crossed_b && (oe == 0 || oe == cross_e);
            if (wgt <= 0.0 && !crossed) continue;
            const voxel_t *vn = layer + ob * sb + oe * se;
            if (anchor_of(vn) == ANCHOR_BLOCKED) {
                if (crossed) return 0.0;
                continue;
            }
            if (wgt > 0.0)
                vis += wgt * neighbour_visibility(vn, g->anchors, ea, db - ob, de - oe, a, near);
        }
    }
    return vis;
}

/* The 3 x 3 x 3 block around a voxel: cell k = (oz + 1) * 9 + (oy + 1) * 3 + ox + 1 holds
 * offset (ox, oy, oz); 13 is the voxel itself. */
#define CELL(ox, oy, oz) (((oz) + 1) * 9 + ((oy) + 1) * 3 + (ox) + 1)
#define BIT(mask, ox, oy, oz) (((mask) >> CELL(ox, oy, oz)) & 1u)

/* Is the free neighbour at offset (ox, oy, oz) joined to the voxel through free voxels of the
 * 2 x 2 x 2 block they span (not only along an edge or at a corner between blocked voxels)?
 * free: bit CELL(...) set for the free voxels of the block around the voxel. */
static inline int touching(uint32_t free, int ox, int oy, int oz) {
    int n = (ox != 0) + (oy != 0) + (oz != 0);
    if (n <= 1) return 1;
    if (n == 2) {
        if (!ox) return BIT(free, 0, oy, 0) || BIT(free, 0, 0, oz);
        if (!oy) return BIT(free, ox, 0, 0) || BIT(free, 0, 0, oz);
        return BIT(free, ox, 0, 0) || BIT(free, 0, oy, 0);
    }
    /* a corner neighbour: through a face neighbour and then an edge neighbour */
    return (BIT(free, ox, 0, 0) && (BIT(free, ox, oy, 0) || BIT(free, ox, 0, oz))) ||
           (BIT(free, 0, oy, 0) && (BIT(free, ox, oy, 0) || BIT(free, 0, oy, oz))) ||
           (BIT(free, 0, 0, oz) && (BIT(free, ox, 0, oz) || BIT(free, 0, oy, oz)));
}

/* The corners of a voxel's cube (bit c for corner c: x half (c & 1), y half (c & 2), z half
 * (c & 4), the upper half when set) that the cube of the neighbour at (ox, oy, oz) shares. */
static inline uint32_t shared_corners(int ox, int oy, int oz) {
    /* by offset - 1 along each axis: the lower half, both, the upper half */
    static const uint8_t along_x[3] = {0x55, 0xFF, 0xAA}, along_y[3] = {0x33, 0xFF, 0xCC};
    static const uint8_t along_z[3] = {0x0F, 0xFF, 0xF0};
    return (uint32_t)(along_x[ox + 1] & along_y[oy + 1] & along_z[oz + 1]);
}

/* The anchor failed for voxel v: the best of the finished neighbours' visible anchors, a corner
 * of v's cube and a finished neighbour's centre. Returns the distance and sets *best_anchor
 * (-1 when no neighbour is finished) and *best_vis.
 *
 * The 26 neighbours usually hold two or three anchors between them: each distinct anchor is
 * tested for visibility and measured to the corners once (the corners every neighbour holding
 * it shares with v), which gives the same minimum as going neighbour by neighbour. */
static double bend(grid_t *g, Py_ssize_t x, Py_ssize_t y, Py_ssize_t z, int32_t failed_anchor,
                   int32_t *best_anchor, double *best_vis) {
    static const double step_length[4] = {0.0, 1.0, 1.4142135623730951, 1.7320508075688772};
    double best = INFINITY;
    int32_t best_id = -1;
    *best_vis = 1.0;
    const voxel_t *centre = &g->vox[at(g, x, y, z)];
    const voxel_t *cells[27];
    uint32_t free = 0, done = 0;
    for (int oz = -1, k = 0; oz <= 1; oz++)
        for (int oy = -1; oy <= 1; oy++)
            for (int ox = -1; ox <= 1; ox++, k++) {
                const voxel_t *vn = centre + oz * g->nxy + oy * g->nx + ox;
                cells[k] = vn;
                if (k == 13 || anchor_of(vn) == ANCHOR_BLOCKED) continue;
                free |= 1u << k;
                if (finished(vn)) done |= 1u << k;
            }
    /* the distinct anchors of the finished neighbours, in the neighbours' order, with the
     * corners of v's cube that they reach through a neighbour touching v */
    int32_t ids[26];
    uint32_t corners[26];
    int n_ids = 0;
    uint32_t touch = 0;
    for (int oz = -1, k = 0; oz <= 1; oz++)
        for (int oy = -1; oy <= 1; oy++)
            for (int ox = -1; ox <= 1; ox++, k++) {
                if (!((done >> k) & 1u)) continue;
                int32_t an = (int32_t)anchor_of(cells[k]);
                int j = 0;
                while (j < n_ids && ids[j] != an) j++;
                if (j == n_ids) {
                    ids[n_ids] = an;
                    corners[n_ids++] = 0;
                }
                if (touching(free, ox, oy, oz)) {
                    touch |= 1u << k;
                    corners[j] |= shared_corners(ox, oy, oz);
                }
            }
    double corner_base[8];
    for (int c = 0; c < 8; c++) corner_base[c] = INFINITY;
    for (int j = 0; j < n_ids; j++) {
        const anchor_t *a = &g->anchors[ids[j]];
        if (ids[j] != failed_anchor) {
            double d = via_anchor(a, (double)x, (double)y, (double)z);
            if (d < best) {
                double vis = anchor_visibility(g, x, y, z, a);
                if (vis >= VISIBLE) {
                    best = d;
                    best_id = ids[j];
                    *best_vis = vis;
                }
            }
        }
        for (int c = 0; c < 8; c++) {
            if (!((corners[j] >> c) & 1u)) continue;
            double cx = (c & 1) ? 0.5 : -0.5, cy = (c & 2) ? 0.5 : -0.5, cz = (c & 4) ? 0.5 : -0.5;
            double b = via_anchor(a, x + cx, y + cy, z + cz);
            if (b < corner_base[c]) corner_base[c] = b;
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
    int best_k = -1;
    for (int oz = -1, k = 0; oz <= 1; oz++)
        for (int oy = -1; oy <= 1; oy++)
            for (int ox = -1; ox <= 1; ox++, k++) {
                if (!((touch >> k) & 1u)) continue;
                double d = cells[k]->dist + step_length[(ox != 0) + (oy != 0) + (oz != 0)];
                if (d >= best) continue;
                best = d;
                best_k = k;
            }
    if (best_k >= 0) {
        int ox = best_k % 3 - 1, oy = (best_k / 3) % 3 - 1, oz = best_k / 9 - 1;
        best_id = add_anchor(g, (double)(x + ox), (double)(y + oy), (double)(z + oz),
                             cells[best_k]->dist);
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

#undef BIT
#undef CELL

/* Offer anchor a to the neighbour vu = (ux, uy, uz) of a voxel just finished, at squared
 * offsets (sx, sy, sz) from a; same is the tag an unfinished voxel already offered a has. */
#define OFFER(vu, ux, uy, uz, sx, sy, sz)                                                       \
    do {                                                                                       \
        voxel_t *u_ = (vu);                                                                    \
        uint32_t t_ = u_->tag;                                                                 \
        /* blocked (the frame too), finished, or offered a already: nothing changes */        \
        if ((t_ & 0xFFu) || (t_ >> 8) == ANCHOR_BLOCKED) break;                                \
        if (t_ == same && u_->dist < INFINITY) break;                                          \
        float d_ = (float)(a->base + sqrt((sx) + (sy) + (sz)));                                \
        if (d_ < u_->dist) {                                                                   \
            u_->dist = d_;                                                                     \
            u_->tag = same;                                                                    \
            queue_push(g, PACK(ux, uy, uz), d_);                                               \
        }                                                                                      \
    } while (0)

static void run(grid_t *g) {
    const Py_ssize_t sy = g->nx, sz = g->nxy;
    while (!g->failed) {
        voxel_t *vv = NULL;
        item_t item = queue_pop(g, &vv);
        if (!item) break;
        Py_ssize_t x = item & MASK21, y = (item >> 21) & MASK21, z = item >> 42;
        int32_t av = (int32_t)anchor_of(vv);
        double vis = anchor_visibility(g, x, y, z, &g->anchors[av]);
        if (vis < VISIBLE) {
            int32_t na = -1;
            double d = bend(g, x, y, z, av, &na, &vis);
            if (g->failed) break;
            if (na < 0) {
                /* nothing finished around v sees anything (a seed hidden from the source):
                 * wait for a neighbour to reach it */
                vv->dist = INFINITY;
                continue;
            }
            set_anchor(vv, (uint32_t)na);
            vv->dist = (float)d;
            if (queue_later(g, vv->dist)) {
                queue_push(g, item, vv->dist);
                continue;
            }
            av = na;
        }
        finish(vv, vis);
        const anchor_t *a = &g->anchors[av];
        const uint32_t same = (uint32_t)av << 8; /* the tag of an unfinished voxel on a's path */
        /* (x +- 1 - a.x) is exact in double, as is x - a.x: the same sums as via_anchor's */
        double dx = (double)x - a->x, dy = (double)y - a->y, dz = (double)z - a->z;
        double dx2 = dx * dx, dy2 = dy * dy, dz2 = dz * dz;
        double xp = dx + 1.0, xm = dx - 1.0, yp = dy + 1.0, ym = dy - 1.0;
        double zp = dz + 1.0, zm = dz - 1.0;
        OFFER(vv + 1, x + 1, y, z, xp * xp, dy2, dz2);
        OFFER(vv - 1, x - 1, y, z, xm * xm, dy2, dz2);
        OFFER(vv + sy, x, y + 1, z, dx2, yp * yp, dz2);
        OFFER(vv - sy, x, y - 1, z, dx2, ym * ym, dz2);
        OFFER(vv + sz, x, y, z + 1, dx2, dy2, zp * zp);
        OFFER(vv - sz, x, y, z - 1, dx2, dy2, zm * zm);
    }
}

#undef OFFER

/* Bounding box lo..hi (inclusive, per axis x, y, z) of the free voxels of blocked[z, y, x];
 * hi[0] stays -1 when every voxel is blocked. */
static void free_box(const uint8_t *blocked, Py_ssize_t nz, Py_ssize_t ny, Py_ssize_t nx,
                     Py_ssize_t lo[3], Py_ssize_t hi[3]) {
    for (Py_ssize_t z = 0; z < nz; z++)
        for (Py_ssize_t y = 0; y < ny; y++) {
            const uint8_t *row = blocked + (z * ny + y) * nx;
            const uint8_t *first = memchr(row, 0, (size_t)nx);
            if (!first) continue;
            Py_ssize_t x0 = first - row, x1 = nx - 1;
            while (row[x1]) x1--;
            if (x0 < lo[0]) lo[0] = x0;
            if (x1 > hi[0]) hi[0] = x1;
            if (y < lo[1]) lo[1] = y;
            if (y > hi[1]) hi[1] = y;
            if (z < lo[2]) lo[2] = z;
            if (z > hi[2]) hi[2] = z;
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
    if (nz <= 0 || ny <= 0 || nx <= 0 || nz * ny * nx >= INT32_MAX || nx >= MAX_SIDE ||
        ny >= MAX_SIDE || nz >= MAX_SIDE) {
        PyErr_SetString(PyExc_ValueError, "grid must be non-empty, hold fewer than 2**31 voxels "
                                          "and fewer than 2**21 - 2 along each axis");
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
    const int64_t *seeds = b_seeds.buf;
    const int32_t *seed_anchor = b_seed_anchor.buf;
    const double *anchors = b_anchors.buf;
    int bad_input = 0;
    Py_ssize_t result = 0;

    Py_BEGIN_ALLOW_THREADS;
    for (Py_ssize_t i = 0; i < k; i++) {
        int64_t s = seeds[i];
        int32_t a = seed_anchor[i];
        if (s < 0 || s >= n || a < 0 || a >= m || blocked[s] || m > (Py_ssize_t)MAX_ANCHORS) {
            bad_input = 1;
            break;
        }
    }
    /* the box of the free voxels, and a frame of one blocked voxel around it */
    Py_ssize_t lo[3] = {nx, ny, nz}, hi[3] = {-1, -1, -1};
    if (!bad_input) free_box(blocked, nz, ny, nx, lo, hi);
    if (!bad_input && hi[0] >= 0) {
        /* box voxel (x, y, z) is grid voxel (x + shift[0], y + shift[1], z + shift[2]); the
         * free box is at 1..size in the box, the rest (the frame) is blocked */
        Py_ssize_t shift[3], size[3], dims[3];
        for (int i = 0; i < 3; i++) {
            shift[i] = lo[i] - 1;
            size[i] = hi[i] - lo[i] + 1;
            dims[i] = size[i] + 2;
        }
        g.nx = dims[0];
        g.ny = dims[1];
        g.nz = dims[2];
        g.nxy = g.nx * g.ny;
        g.vox = PyMem_RawMalloc((size_t)(g.nx * g.ny * g.nz) * sizeof(voxel_t));
        if (!g.vox) g.failed = 1;
        for (Py_ssize_t z = 0; z < g.nz && !g.failed; z++)
            for (Py_ssize_t y = 0; y < g.ny; y++) {
                int inside = z >= 1 && y >= 1 && z <= size[2] && y <= size[1];
                Py_ssize_t src = ((z + shift[2]) * ny + y + shift[1]) * nx + shift[0];
                for (Py_ssize_t x = 0; x < g.nx; x++) {
                    voxel_t *v = &g.vox[at(&g, x, y, z)];
                    if (inside && x >= 1 && x <= size[0] && !blocked[src + x]) {
                        v->dist = out[src + x];
                        set_anchor(v, 0u);
                    } else {
                        v->dist = INFINITY;
                        set_anchor(v, ANCHOR_BLOCKED);
                    }
                }
            }
        for (Py_ssize_t i = 0; i < m && !g.failed; i++)
            add_anchor(&g, anchors[4 * i] - shift[0], anchors[4 * i + 1] - shift[1],
                       anchors[4 * i + 2] - shift[2], anchors[4 * i + 3]);
        for (Py_ssize_t i = 0; i < k && !g.failed; i++) {
            int64_t s = seeds[i];
            int32_t a = seed_anchor[i];
            Py_ssize_t x = s % nx - shift[0], y = (s / nx) % ny - shift[1];
            Py_ssize_t z = s / (nx * ny) - shift[2];
            voxel_t *v = &g.vox[at(&g, x, y, z)];
            double d = via_anchor(&g.anchors[a], (double)x, (double)y, (double)z);
            if ((float)d < v->dist) {
                v->dist = (float)d;
                set_anchor(v, (uint32_t)a);
                queue_push(&g, PACK(x, y, z), v->dist);
            }
        }
        if (!g.failed) {
            run(&g);
            for (Py_ssize_t z = 1; z <= size[2]; z++)
                for (Py_ssize_t y = 1; y <= size[1]; y++) {
                    float *dst = out + ((z + shift[2]) * ny + y + shift[1]) * nx + shift[0];
                    for (Py_ssize_t x = 1; x <= size[0]; x++) {
                        const voxel_t *v = &g.vox[at(&g, x, y, z)];
                        if (anchor_of(v) != ANCHOR_BLOCKED) dst[x] = v->dist;
                    }
                }
        }
    } else if (!bad_input) {
        /* no free voxel: nothing to reach, the anchors are the given ones */
        g.n_anchors = m;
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
