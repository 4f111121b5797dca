// The part of NiTE 2's C ABI (NiteCAPI.h, NiteCTypes.h, NiteCEnums.h of NiTE 2.2) that
// PairLab calls, declared here because NiTE2 is not installed at build time: the library is
// opened with dlopen and these declarations must match its binary layout. Written from the
// published headers' structure; checked only against tests/capture/nite2_standin.
#pragma once

extern "C" {

typedef int NiteStatus;  // enum NiteStatus
enum {
  NITE_STATUS_OK = 0,
  NITE_STATUS_ERROR = 1,
  NITE_STATUS_BAD_USER_ID = 2,
  NITE_STATUS_OUT_OF_FLOW = 3,
};

typedef int NiteSkeletonState;
enum {
  NITE_SKELETON_NONE = 0,
  NITE_SKELETON_CALIBRATING = 1,
  NITE_SKELETON_TRACKED = 2,
};

enum {  // NiteUserState bits
  NITE_USER_STATE_VISIBLE = 1,
  NITE_USER_STATE_NEW = 2,
  NITE_USER_STATE_LOST = 4,
};

#define PAIRLAB_NITE_JOINT_COUNT 15
#define PAIRLAB_NITE_POSE_COUNT 2

typedef short int NiteUserId;
typedef struct NiteUserTracker* NiteUserTrackerHandle;

typedef struct {
  float x, y, z;
} NitePoint3f;

typedef struct {
  float x, y, z, w;
} NiteQuaternion;

typedef struct {
  int jointType;             // NiteJointType: the index in the nite2 layout
  NitePoint3f position;      // millimetres, OpenNI world coordinates
  float positionConfidence;  // 0..1
  NiteQuaternion orientation;
  float orientationConfidence;
} NiteSkeletonJoint;

typedef struct {
  NitePoint3f min;
  NitePoint3f max;
} NiteBoundingBox;

typedef struct {
  int type;
  int state;
} NitePoseData;

typedef struct {
  NiteSkeletonJoint joints[PAIRLAB_NITE_JOINT_COUNT];
  NiteSkeletonState state;
} NiteSkeleton;

typedef struct {
  NiteUserId id;
  NiteBoundingBox boundingBox;
  NitePoint3f centerOfMass;
  int state;  // NiteUserState bits
  NiteSkeleton skeleton;
  NitePoseData poses[PAIRLAB_NITE_POSE_COUNT];
} NiteUserData;

typedef struct {
  NiteUserId* pixels;
  int width;
  int height;
  int stride;
} NiteUserMap;

typedef struct {
  NitePoint3f point;
  NitePoint3f normal;
} NitePlane;

typedef struct {
  int userCount;
  NiteUserData* pUser;
  NiteUserMap userMap;
  void* pDepthFrame;             // OniFrame*
  unsigned long long timestamp;  // microseconds, the depth frame's
  int frameIndex;
  float floorConfidence;
  NitePlane floor;
} NiteUserTrackerFrame;

typedef void (*OniGeneralCallback)(void* cookie);
typedef struct {
  OniGeneralCallback readyForNextFrame;
} NiteUserTrackerCallbacks;

typedef struct {
  int major;
  int minor;
  int maintenance;
  int build;
} NiteVersion;

// The functions PairLab resolves with dlsym (names as exported by libNiTE2.so).
typedef NiteStatus (*niteInitialize_fn)();
typedef void (*niteShutdown_fn)();
typedef NiteVersion (*niteGetVersion_fn)();
typedef NiteStatus (*niteInitializeUserTracker_fn)(NiteUserTrackerHandle*);
typedef NiteStatus (*niteShutdownUserTracker_fn)(NiteUserTrackerHandle);
typedef NiteStatus (*niteStartSkeletonTracking_fn)(NiteUserTrackerHandle, NiteUserId);
typedef NiteStatus (*niteRegisterUserTrackerCallbacks_fn)(NiteUserTrackerHandle,
                                                          NiteUserTrackerCallbacks*, void*);
typedef void (*niteUnregisterUserTrackerCallbacks_fn)(NiteUserTrackerHandle,
                                                      NiteUserTrackerCallbacks*);
typedef NiteStatus (*niteReadUserTrackerFrame_fn)(NiteUserTrackerHandle, NiteUserTrackerFrame**);
typedef NiteStatus (*niteUserTrackerFrameRelease_fn)(NiteUserTrackerHandle, NiteUserTrackerFrame*);
}
