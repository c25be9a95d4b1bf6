
export{t as RoomCanvasCard}from"./chunks/roomcanvas-card-BRpBg6Pb.js";