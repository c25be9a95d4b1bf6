"""RoomCanvas preprocessing: from a floor plan to a bundle the integration and the card read."""

__version__ = "0.1.0"
