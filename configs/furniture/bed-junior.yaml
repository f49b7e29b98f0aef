name: bed-junior
roles: ["furniture"]
description: "Child bed (Bedroom), the catalogue's juniorBed; unseen by every pair."
dimensions: [1.057, 1.978, 0.656]
licence: CC-BY-3.0
attribution: "SirOccor & eTeks"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-BY.sh3f
  path: blendswap-cc-by/juniorBed/juniorBed.obj
  up: y
  size: [1.057, 1.978, 0.656]
  licence: CC-BY-3.0
  creator: "SirOccor & eTeks (Child bed, Sweet Home 3D catalogue BlendSwap-CC-BY.sh3f)"
furniture:
  kind: bed
  model: "Blend Swap CC-BY#juniorBed"
  against_wall: true
