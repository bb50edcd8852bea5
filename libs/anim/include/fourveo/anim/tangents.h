#pragma once
// Tangent rules (Maya's, as implemented by Autodesk AnimX). A non-fixed tangent's vector is
// (x, slope·x) with x the length of the adjacent span on its side (in: t − t_prev, out:
// t_next − t), so a weighted auto curve puts its control points at the thirds of each span. An
// end key copies the other side's span length; a lone key uses x = 1 frame (its slope is 0).
// Non-weighted curves use only the slope, so the same vectors serve both kinds of curve (AnimX
// normalises non-weighted vectors, which changes no slope and so no value).
#include <fourveo/anim/key.h>

#include <span>

namespace fourveo::anim {

/// Maya's clamped auto slope for `key` between `prev` and `next` (either may be null).
/// With both neighbours: target = (v_n − v_p)/(t_n − t_p), p3 = 3(v − v_p)/(t − t_p),
/// n3 = 3(v_n − v)/(t_n − t). A local extreme or a plateau (p3·n3 ≤ 0) is flat; otherwise the
/// target is clamped to the smaller in magnitude of p3 and n3, which keeps both control points
/// inside the value range of their span, so no span overshoots. An end key is flat.
/// (AnimX differs in one corner only: a key whose next neighbour has exactly its value while the
/// previous one is higher gets a sloped tangent there, which overshoots; we keep it flat.)
double autoTangentSlope(const Key *prev, const Key &key, const Key *next);

/// Spline slope (v_n − v_p)/(t_n − t_p); an end key takes the slope of its one neighbour chord
/// (so linear infinity continues the end chord), a lone key 0.
double splineTangentSlope(const Key *prev, const Key &key, const Key *next);

/// Recomputes every non-Fixed tangent vector of `keys` (sorted by frame, distinct frames) from
/// its type: auto, spline, linear (the chord to the neighbour on that side; at an end, the chord
/// on the other side), flat, stepped and stepped-next (flat: the span holds).
void updateTangents(std::span<Key> keys);

/// Maya's Unify Tangents: the in and out vectors of `key` turned to one direction, the mean of
/// their two angles in the (frame, value) plane, each keeping its length, so the curve is
/// smooth at the key (equal slopes). Nothing changes (false) when they already agree, or when
/// a tangent is vertical (x = 0). The vectors are to be set as Fixed tangents.
bool unifiedTangents(const Key &key, Tangent &in, Tangent &out);

/// The out (or in) vector that keeps a unified key smooth when its other handle is dragged to
/// `dragged`: `other` turned to the dragged vector's direction, keeping its own length.
Tangent followingTangent(const Tangent &dragged, const Tangent &other);

} // namespace fourveo::anim
