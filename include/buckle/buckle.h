/* buckle/buckle.h — umbrella header of libbuckle: every public header. */
#ifndef BUCKLE_BUCKLE_H
#define BUCKLE_BUCKLE_H

#include "buckle/adiabatic.h"
#include "buckle/amplification.h"
#include "buckle/boundary.h"
#include "buckle/confined.h"
#include "buckle/scene.h"
#include "buckle/similarity.h"
#include "buckle/status.h"
#include "buckle/units.h"

#define BK_VERSION "0.1.0"

#endif
