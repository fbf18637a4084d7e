# ARTSS default spacecraft: a geostationary communications satellite of the paper's class
# (momentum-bias three-axis control with a pitch wheel on a pivot, roll/yaw magnetic torquer,
# REAs and EHTs, Ku-band payload). Each model that runs on this spacecraft is named under
# `models`; its parameters are the section of the same name. Units are SI unless a key says so.
name: artss-geo
description: Geostationary communications satellite, momentum-bias three-axis stabilised
models: []
