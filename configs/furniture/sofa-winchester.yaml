name: sofa-winchester
roles: ["furniture"]
description: "Winchester sofa (Living room), the catalogue's winchesterSofa; unseen by every pair."
dimensions: [2.319, 0.938, 0.804]
licence: CC0-1.0
attribution: "Gnanasaireddy"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/winchesterSofa/winchesterSofa.obj
  up: y
  size: [2.319, 0.938, 0.804]
  licence: CC0-1.0
  creator: "Gnanasaireddy (Winchester sofa, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
furniture:
  kind: sofa
  model: "Blend Swap CC-0#winchesterSofa"
  against_wall: true
