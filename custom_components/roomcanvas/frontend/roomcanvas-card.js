
export{t as RoomCanvasCard}from"./chunks/roomcanvas-card-CmV6ubiQ.js";