<world><group><models>
<model file="gone.3d" />
<model file="gone.3d" />
<model file="gone.3d" />
<model file="other.3d" />
</models></group></world>