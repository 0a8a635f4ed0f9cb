<world><group><models><model file="m.3d" /><model file="box_1_2.3d" />
</models></group></world>