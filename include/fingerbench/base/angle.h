/* angle.h - degrees and radians: the model computes in radians and people read degrees; one
 * pair of factors, so that every value converts the same way wherever it is shown. */
#ifndef FINGERBENCH_ANGLE_H
#define FINGERBENCH_ANGLE_H

#include <math.h>

#define FB_RAD_PER_DEG (M_PI / 180.0)
#define FB_DEG_PER_RAD (180.0 / M_PI)

#endif
