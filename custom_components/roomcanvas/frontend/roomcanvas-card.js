
export{t as RoomCanvasCard}from"./chunks/roomcanvas-card-R1e-Z8sI.js";