name: shelf-bookcase
roles: ["furniture"]
description: "Bookcase (Living room), the catalogue's bookcase; unseen by every pair."
dimensions: [1.664, 0.331, 1.864]
licence: CC-BY-3.0
attribution: "Gerardbelnder"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-BY.sh3f
  path: blendswap-cc-by/bookcase/bookcase.obj
  up: y
  size: [1.664, 0.331, 1.864]
  licence: CC-BY-3.0
  creator: "Gerardbelnder (Bookcase, Sweet Home 3D catalogue BlendSwap-CC-BY.sh3f)"
furniture:
  kind: shelf
  model: "Blend Swap CC-BY#bookcase"
  against_wall: true
