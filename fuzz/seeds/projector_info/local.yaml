projector_type: Local
