#pragma once
// Everything zipit offers, in pipeline order.
#include "zipit/error.hpp"
#include "zipit/mesh.hpp"
#include "zipit/mesh_build.hpp"
#include "zipit/mesh_io.hpp"
#include "zipit/eigen_adapters.hpp"
#include "zipit/topology.hpp"
#include "zipit/shapes.hpp"
#include "zipit/labels.hpp"
#include "zipit/segmentation_view.hpp"
#include "zipit/decomposition.hpp"
#include "zipit/auto_decompose.hpp"
#include "zipit/param_view.hpp"
