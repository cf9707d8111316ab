projector_type: TransverseMercator
map_origin: {latitude: -33.9, longitude: 18.4, altitude: 12}
