//! The support-tower FMU's shared library: the FMI 2.0 co-simulation API for [`TowerModel`].
use icedsection::tower::TowerModel;

icedsection::export_fmi2!(TowerModel);
