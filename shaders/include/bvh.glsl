// Rays against the scene's BVH in four storage buffers (engine/bvh/BvhLayout.h says every
// byte; the C++ that fills them is engine/bvh/BvhScene.h). The walk is the CPU's
// (engine/bvh/BvhTraversal.cpp), step for step, so the two give the same answers:
//
//     if (bvhOccluded(origin, dir, 0.0, radius)) ...                      // any hit
//     float t; uint triangle, instance;
//     if (bvhIntersect(origin, dir, 0.0, 1e30, t, triangle, instance)) ... // closest hit
//     BvhHit h;
//     if (bvhNearest(origin, dir, 0.0, 1e30, h)) n = bvhHitNormal(h);       // its geometric normal
//
// One node fetch tests both child boxes; the nearer child goes first, the farther waits on a
// stack with its entry distance and is dropped once a closer hit is known. Triangles are
// two-sided and the triangle test is watertight (each edge's sign comes from its two vertices
// alone); `precise` keeps the compiler from fusing those products, which would break that.
// A NaN ray hits nothing. A child link that does not point further into its array (nodes are
// stored parents first) is not followed, so a damaged buffer cannot make the walk loop.
#include "slots.glsl"

struct BvhNode {
    vec3 leftMin;
    uint leftLink;      // bit 31: a leaf, bits 0..30 its first triangle (instance); else a node
    vec3 leftMax;
    uint leftCount;
    vec3 rightMin;
    uint rightLink;
    vec3 rightMax;
    uint rightCount;
};
struct BvhTriangle {
    float p[9];         // v0, v1, v2, object space
    uint id;            // index in the mesh's index array / 3
};
struct BvhInstance {
    vec4 worldToObject[3];   // rows of the inverse of the instance's transform
    uint firstNode;
    uint firstTriangle;
    uint mesh;
    uint id;
};

layout(std430, binding = RTGI_BUF_BVH_NODES) readonly buffer BvhNodes { BvhNode bvhNodes[]; };
layout(std430, binding = RTGI_BUF_BVH_TRIANGLES) readonly buffer BvhTriangles { BvhTriangle bvhTriangles[]; };
layout(std430, binding = RTGI_BUF_BVH_TOP_NODES) readonly buffer BvhTopNodes { BvhNode bvhTopNodes[]; };
layout(std430, binding = RTGI_BUF_BVH_INSTANCES) readonly buffer BvhInstances { BvhInstance bvhInstances[]; };

const uint BVH_LEAF = 0x80000000u;
const int BVH_MAX_DEPTH = 64;      // BvhLayout.h kMaxDepth: deeper builds are refused
const float BVH_WIDEN = 1.0000004; // the slab test's exit widened by a few ulps (Ize 2013)

struct BvhRay {
    vec3 origin, dir, invDir;
    float tnear;
};

BvhRay bvhMakeRay(vec3 origin, vec3 dir, float tnear) {
    BvhRay r;
    r.origin = origin;
    r.dir = dir;
    r.tnear = tnear;
    // A zero component would make 0 * inf = NaN in the slab test; a huge finite inverse of
    // the component's sign keeps the slab's answer.
    for (int k = 0; k < 3; ++k) {
        bool negative = (floatBitsToUint(dir[k]) & 0x80000000u) != 0u;
        r.invDir[k] = 1.0 / (abs(dir[k]) > 1e-20 ? dir[k] : (negative ? -1e-20 : 1e-20));
    }
    return r;
}

bool bvhEnters(BvhRay r, vec3 lo, vec3 hi, float tfar, out float tEntry) {
    precise vec3 t0 = (lo - r.origin) * r.invDir, t1 = (hi - r.origin) * r.invDir;
    vec3 tn = min(t0, t1), tf = max(t0, t1);
    float enter = max(max(tn.x, tn.y), max(tn.z, r.tnear));
    precise float exit = min(min(min(tf.x, tf.y), tf.z) * BVH_WIDEN, tfar);
    tEntry = enter;
    return enter <= exit;
}

// (x cross y) . d, written out in the CPU's order.
float bvhVolume(vec3 x, vec3 y, vec3 d) {
    precise float cx = x.y * y.z - y.y * x.z;
    precise float cy = x.z * y.x - y.z * x.x;
    precise float cz = x.x * y.y - y.x * x.y;
    precise float v = cx * d.x + cy * d.y + cz * d.z;
    return v;
}

bool bvhHitTriangle(BvhRay r, uint index, float tfar, out float t) {
    t = 0.0;
    vec3 v0 = vec3(bvhTriangles[index].p[0], bvhTriangles[index].p[1], bvhTriangles[index].p[2]);
    vec3 v1 = vec3(bvhTriangles[index].p[3], bvhTriangles[index].p[4], bvhTriangles[index].p[5]);
    vec3 v2 = vec3(bvhTriangles[index].p[6], bvhTriangles[index].p[7], bvhTriangles[index].p[8]);
    precise vec3 a = v0 - r.origin, b = v1 - r.origin, c = v2 - r.origin;
    float u = bvhVolume(b, c, r.dir), v = bvhVolume(c, a, r.dir), w = bvhVolume(a, b, r.dir);
    if (!((u >= 0.0 && v >= 0.0 && w >= 0.0) || (u <= 0.0 && v <= 0.0 && w <= 0.0))) return false;
    precise vec3 e1 = v1 - v0, e2 = v2 - v0;
    precise vec3 ng = vec3(e1.y * e2.z - e2.y * e1.z, e1.z * e2.x - e2.z * e1.x, e1.x * e2.y - e2.x * e1.y);
    precise float den = ng.x * r.dir.x + ng.y * r.dir.y + ng.z * r.dir.z;
    if (den == 0.0) return false;   // degenerate, or the ray lies in the plane
    precise float num = ng.x * a.x + ng.y * a.y + ng.z * a.z;
    t = num / den;
    return t >= r.tnear && t <= tfar && !isinf(t) && !isnan(t);
}

// A node's two children in the order the walk takes them: the one the ray enters first.
struct BvhChildren {
    uint link[2];
    uint count[2];
    bool hit[2];
    float entry[2];
};

BvhChildren bvhChildren(BvhRay r, BvhNode n, float tfar) {
    float tl, tr;
    bool hitL = bvhEnters(r, n.leftMin, n.leftMax, tfar, tl);
    bool hitR = bvhEnters(r, n.rightMin, n.rightMax, tfar, tr);
    bool rightFirst = hitR && (!hitL || tr < tl);
    BvhChildren c;
    c.link = uint[2](rightFirst ? n.rightLink : n.leftLink, rightFirst ? n.leftLink : n.rightLink);
    c.count = uint[2](rightFirst ? n.rightCount : n.leftCount, rightFirst ? n.leftCount : n.rightCount);
    c.hit = bool[2](rightFirst ? hitR : hitL, rightFirst ? hitL : hitR);
    c.entry = float[2](rightFirst ? tr : tl, rightFirst ? tl : tr);
    return c;
}

// One mesh's tree, from its first node and triangle in the shared arrays. Shrinks tfar to
// each hit (closest hit) or stops at the first (anyHit); true when something was hit, and
// `slot` is then the hit triangle's index in bvhTriangles.
bool bvhTraceMesh(BvhRay r, uint firstNode, uint firstTriangle, bool anyHit, inout float tfar, inout uint slot) {
    uint stackNode[BVH_MAX_DEPTH];
    float stackEntry[BVH_MAX_DEPTH];
    int sp = 0;
    uint current = 0u;
    bool found = false;
    uint nodeCount = uint(bvhNodes.length());
    for (;;) {
        BvhChildren c = bvhChildren(r, bvhNodes[firstNode + current], tfar);
        uint next = BVH_LEAF;
        for (int k = 0; k < 2; ++k) {
            if (!c.hit[k]) continue;
            if ((c.link[k] & BVH_LEAF) != 0u) {
                uint first = c.link[k] & ~BVH_LEAF;
                for (uint i = first; i < first + c.count[k]; ++i) {
                    float t;
                    if (bvhHitTriangle(r, firstTriangle + i, tfar, t)) {
                        found = true;
                        slot = firstTriangle + i;
                        if (anyHit) return true;
                        tfar = t;
                    }
                }
            } else if (c.link[k] <= current || firstNode + c.link[k] >= nodeCount) {
                continue;   // not further on: a damaged tree
            } else if (next == BVH_LEAF) {
                next = c.link[k];
            } else if (c.entry[k] <= tfar && sp < BVH_MAX_DEPTH) {
                stackNode[sp] = c.link[k];
                stackEntry[sp] = c.entry[k];
                ++sp;
            }
        }
        while (next == BVH_LEAF) {
            if (sp == 0) return found;
            --sp;
            if (stackEntry[sp] <= tfar) next = stackNode[sp];
        }
        current = next;
    }
    return found;
}

// The top level: instances at its leaves, each ray taken into the instance's object space
// (an affine map keeps t), then that instance's mesh tree. A loop of its own beside
// bvhTraceMesh's: GLSL 4.50 has no reference to a buffer, so one walk cannot serve both arrays.
// On a hit, `slot` is the triangle's index in bvhTriangles and `instanceSlot` the instance's
// in bvhInstances.
bool bvhTraceScene(BvhRay r, bool anyHit, inout float tfar, inout uint slot, inout uint instanceSlot) {
    if (bvhTopNodes.length() == 0) return false;
    uint stackNode[BVH_MAX_DEPTH];
    float stackEntry[BVH_MAX_DEPTH];
    int sp = 0;
    uint current = 0u;
    bool found = false;
    uint nodeCount = uint(bvhTopNodes.length());
    for (;;) {
        BvhChildren c = bvhChildren(r, bvhTopNodes[current], tfar);
        uint next = BVH_LEAF;
        for (int k = 0; k < 2; ++k) {
            if (!c.hit[k]) continue;
            if ((c.link[k] & BVH_LEAF) != 0u) {
                uint first = c.link[k] & ~BVH_LEAF;
                for (uint i = first; i < first + c.count[k]; ++i) {
                    BvhInstance inst = bvhInstances[i];
                    vec4 o = vec4(r.origin, 1.0), d = vec4(r.dir, 0.0);
                    precise vec3 lo = vec3(dot(inst.worldToObject[0], o), dot(inst.worldToObject[1], o), dot(inst.worldToObject[2], o));
                    precise vec3 ld = vec3(dot(inst.worldToObject[0], d), dot(inst.worldToObject[1], d), dot(inst.worldToObject[2], d));
                    uint hitSlot = 0u;
                    if (bvhTraceMesh(bvhMakeRay(lo, ld, r.tnear), inst.firstNode, inst.firstTriangle, anyHit, tfar, hitSlot)) {
                        found = true;
                        slot = hitSlot;
                        instanceSlot = i;
                        if (anyHit) return true;
                    }
                }
            } else if (c.link[k] <= current || c.link[k] >= nodeCount) {
                continue;
            } else if (next == BVH_LEAF) {
                next = c.link[k];
            } else if (c.entry[k] <= tfar && sp < BVH_MAX_DEPTH) {
                stackNode[sp] = c.link[k];
                stackEntry[sp] = c.entry[k];
                ++sp;
            }
        }
        while (next == BVH_LEAF) {
            if (sp == 0) return found;
            --sp;
            if (stackEntry[sp] <= tfar) next = stackNode[sp];
        }
        current = next;
    }
    return found;
}

bool bvhUsable(vec3 origin, vec3 dir, float tnear, float tfar) {
    return !isnan(origin.x + origin.y + origin.z + dir.x + dir.y + dir.z) && !isnan(tnear) && !isnan(tfar) && tnear <= tfar;
}

// Whether origin + t dir, t in [tnear, tfar], hits any triangle of the scene.
bool bvhOccluded(vec3 origin, vec3 dir, float tnear, float tfar) {
    if (!bvhUsable(origin, dir, tnear, tfar)) return false;
    uint slot = 0u, instanceSlot = 0u;
    return bvhTraceScene(bvhMakeRay(origin, dir, tnear), true, tfar, slot, instanceSlot);
}

// The nearest hit as the arrays hold it: t (in units of |dir|), the triangle's index in
// bvhTriangles and the instance's in bvhInstances.
struct BvhHit {
    float t;
    uint triangleSlot;
    uint instanceSlot;
};

bool bvhNearest(vec3 origin, vec3 dir, float tnear, float tfar, out BvhHit hit) {
    hit.t = tfar;
    hit.triangleSlot = 0u;
    hit.instanceSlot = 0u;
    if (!bvhUsable(origin, dir, tnear, tfar)) return false;
    return bvhTraceScene(bvhMakeRay(origin, dir, tnear), false, hit.t, hit.triangleSlot, hit.instanceSlot);
}

// The nearest hit: its t (in units of |dir|), triangle (its index in its mesh's index array
// / 3) and instance (BvhInstance::id).
bool bvhIntersect(vec3 origin, vec3 dir, float tnear, float tfar, out float t, out uint triangle, out uint instance) {
    BvhHit h;
    bool hit = bvhNearest(origin, dir, tnear, tfar, h);
    t = h.t;
    triangle = hit ? bvhTriangles[h.triangleSlot].id : 0u;
    instance = hit ? bvhInstances[h.instanceSlot].id : 0u;
    return hit;
}

// A hit triangle's geometric normal in the space the ray was traced in: the object-space
// (v1 - v0) x (v2 - v0), as the mesh winds it, taken through the inverse transpose of its
// instance's transform, whose columns are worldToObject's rows. Not normalised.
vec3 bvhHitNormal(BvhHit h) {
    uint i = h.triangleSlot;
    vec3 v0 = vec3(bvhTriangles[i].p[0], bvhTriangles[i].p[1], bvhTriangles[i].p[2]);
    vec3 v1 = vec3(bvhTriangles[i].p[3], bvhTriangles[i].p[4], bvhTriangles[i].p[5]);
    vec3 v2 = vec3(bvhTriangles[i].p[6], bvhTriangles[i].p[7], bvhTriangles[i].p[8]);
    vec3 n = cross(v1 - v0, v2 - v0);
    BvhInstance inst = bvhInstances[h.instanceSlot];
    return n.x * inst.worldToObject[0].xyz + n.y * inst.worldToObject[1].xyz + n.z * inst.worldToObject[2].xyz;
}
