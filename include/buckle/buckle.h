/* buckle/buckle.h — umbrella header of libbuckle. */
#ifndef BUCKLE_BUCKLE_H
#define BUCKLE_BUCKLE_H

#include "buckle/amplification.h"
#include "buckle/boundary.h"
#include "buckle/similarity.h"
#include "buckle/status.h"

#define BK_VERSION "0.1.0"

#endif
