// The 3D view's colours (display values in [0, 1], lit geometry is shaded from them). Tests find
// things by these: the wheels are the only orange in the scene.
#pragma once

namespace omnicaster::palette {

struct Rgb {
  float r, g, b;
};

// sky and floor
inline constexpr Rgb kHorizon = {0.925f, 0.933f, 0.945f};  // background and floor fog
inline constexpr Rgb kZenith = {0.760f, 0.815f, 0.880f};
inline constexpr Rgb kFloor = {0.855f, 0.862f, 0.870f};
inline constexpr Rgb kGridMajor = {0.330f, 0.350f, 0.380f};   // 1 m lines
inline constexpr Rgb kGridMinor = {0.640f, 0.655f, 0.675f};   // 0.1 m lines near the base
inline constexpr Rgb kWorldAxisX = {0.780f, 0.240f, 0.220f};  // the world x axis (y = 0)
inline constexpr Rgb kWorldAxisY = {0.200f, 0.580f, 0.280f};  // the world y axis (x = 0)

// the robot
inline constexpr Rgb kDeck = {0.305f, 0.360f, 0.435f};         // chassis plate, slate blue
inline constexpr Rgb kDeckEdge = {0.220f, 0.255f, 0.310f};     // its rim
inline constexpr Rgb kFrontMarker = {0.980f, 0.980f, 0.960f};  // chevron along +x of {B}
inline constexpr Rgb kOrigin = {0.980f, 0.980f, 0.960f};       // the operational point on the deck
inline constexpr Rgb kRing = {0.720f, 0.740f, 0.770f};         // steer bearing rings, aluminium
inline constexpr Rgb kFork = {0.200f, 0.210f, 0.230f};         // fork, bridge and steer post
inline constexpr Rgb kTyre = {0.960f, 0.520f, 0.100f};         // wheel tread, orange
inline constexpr Rgb kTyreDark = {0.780f, 0.370f, 0.060f};     // alternate tread blocks
inline constexpr Rgb kHub = {0.880f, 0.890f, 0.900f};          // wheel disc
inline constexpr Rgb kSpoke = {0.180f, 0.190f, 0.210f};        // spokes (turn with ρ)

// on the floor and the arrows
inline constexpr Rgb kSteerArrow = {0.050f, 0.520f, 0.600f};     // along u_i at each wheel, teal
inline constexpr Rgb kTrailTruth = {0.130f, 0.400f, 0.850f};     // ground-truth path, blue
inline constexpr Rgb kTrailOdometry = {0.820f, 0.200f, 0.560f};  // odometry path, magenta
// a planned route: slow to fast, the obstacles, the footprint along it
inline constexpr Rgb kRouteSlow = {0.950f, 0.620f, 0.080f};  // amber
inline constexpr Rgb kRouteFast = {0.050f, 0.550f, 0.700f};  // teal
inline constexpr Rgb kKeepOut = {0.350f, 0.330f, 0.320f};
inline constexpr Rgb kFootprint = {0.450f, 0.450f, 0.520f};
inline constexpr Rgb kInertia = {0.150f, 0.600f, 0.330f};          // inertia ellipse, green
inline constexpr Rgb kManeuverability = {0.470f, 0.330f, 0.820f};  // maneuverability, violet
inline constexpr Rgb kForce = {0.850f, 0.120f, 0.180f};            // contact forces, crimson
inline constexpr Rgb kShadow = {0.0f, 0.0f, 0.0f};
inline constexpr Rgb kGripLow = {0.180f, 0.620f, 0.330f};   // grip use well inside the cone
inline constexpr Rgb kGripHigh = {0.950f, 0.620f, 0.080f};  // near its edge (0.8)
inline constexpr Rgb kGripLost = {0.860f, 0.100f, 0.150f};  // sliding (1)
// the virtual truss between the contact points, a diverging scale about no force
inline constexpr Rgb kTrussNeutral = {0.560f, 0.575f, 0.600f};      // 0 N
inline constexpr Rgb kTrussCompression = {0.100f, 0.330f, 0.800f};  // pushing the contacts together
inline constexpr Rgb kTrussTension = {0.780f, 0.160f, 0.120f};      // pulling them apart

// the world's obstacles
inline constexpr Rgb kObstacle = {0.640f, 0.600f, 0.540f};       // stone: sides
inline constexpr Rgb kObstacleTop = {0.740f, 0.700f, 0.640f};    // its level walking surfaces
inline constexpr Rgb kObstacleSlope = {0.680f, 0.640f, 0.580f};  // a ramp's slopes
inline constexpr Rgb kBump = {0.250f, 0.250f, 0.270f};           // a cable protector, rubber
inline constexpr Rgb kWetPatch = {0.200f, 0.450f, 0.850f};       // a patch of other friction

}  // namespace omnicaster::palette
