//! The cable-span FMU's shared library: the FMI 2.0 and FMI 3.0 APIs for [`SpanModel`].
use icedsection::span::SpanModel;

icedsection::export_fmi2!(SpanModel);
icedsection::export_fmi3!(SpanModel);
