"""Vehicle description (data) -> mass, stiffness and damping matrices (arrays)."""

from railforce.vehicle.assembly import GRAVITY, VehicleModel, assemble, with_rail_heads

__all__ = ["GRAVITY", "VehicleModel", "assemble", "with_rail_heads"]
