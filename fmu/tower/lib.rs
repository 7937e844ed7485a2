//! The support-tower FMU's shared library: the FMI 2.0 and FMI 3.0 APIs for [`TowerModel`].
use icedsection::tower::TowerModel;

icedsection::export_fmi2!(TowerModel);
icedsection::export_fmi3!(TowerModel);
