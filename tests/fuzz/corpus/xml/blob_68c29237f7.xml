<world><group><models>
    <model file="box_1_1.3d" />
</models></group></world>